#!/usr/bin/env python3
"""Compare one `contour model` run of the x86-64 and the arm64 build (docs/ARM.md).

    arm64_compare.py X86_DIR ARM64_DIR

Each folder holds the normals (normals.csv) and the mesh (mesh.obj) of the
same input. Prints the largest differences and exits 1 when one is beyond the
tolerances stated in docs/ARM.md: the normals' components within 1e-9, the
same number of mesh vertices and triangles, and every vertex within 1e-6 of
the data's diagonal.
"""
import csv
import math
import sys

NORMAL_TOLERANCE = 1e-9
VERTEX_TOLERANCE = 1e-6  # times the diagonal of the input's bounding box


def read_normals(path):
    with open(path, newline="") as f:
        return [row for row in csv.DictReader(f)]


def read_obj(path):
    vertices, faces = [], 0
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                faces += 1
    return vertices, faces


def main(x86_dir, arm_dir):
    ok = True
    x86_normals = read_normals(f"{x86_dir}/normals.csv")
    arm_normals = read_normals(f"{arm_dir}/normals.csv")
    if len(x86_normals) != len(arm_normals):
        print(f"normals: {len(x86_normals)} rows on x86-64, {len(arm_normals)} on arm64")
        return 1
    points = [[float(r[k]) for k in ("x", "y", "z")] for r in x86_normals]
    diagonal = math.dist([min(c) for c in zip(*points)], [max(c) for c in zip(*points)])
    normal_diff = max(abs(float(a[k]) - float(b[k]))
                      for a, b in zip(x86_normals, arm_normals) for k in ("nx", "ny", "nz"))
    print(f"normals: {len(x86_normals)} vertices, largest component difference {normal_diff:.3g}"
          f" (tolerance {NORMAL_TOLERANCE:g})")
    ok &= normal_diff <= NORMAL_TOLERANCE

    x86_vertices, x86_faces = read_obj(f"{x86_dir}/mesh.obj")
    arm_vertices, arm_faces = read_obj(f"{arm_dir}/mesh.obj")
    print(f"mesh: {len(x86_vertices)} vertices, {x86_faces} triangles on x86-64;"
          f" {len(arm_vertices)} vertices, {arm_faces} triangles on arm64")
    if (len(x86_vertices), x86_faces) != (len(arm_vertices), arm_faces):
        return 1
    vertex_diff = max((math.dist(a, b) for a, b in zip(x86_vertices, arm_vertices)), default=0.0)
    print(f"mesh: largest vertex distance {vertex_diff:.3g} m = {vertex_diff / diagonal:.3g} of the"
          f" diagonal {diagonal:.1f} m (tolerance {VERTEX_TOLERANCE:g})")
    ok &= vertex_diff <= VERTEX_TOLERANCE * diagonal
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
