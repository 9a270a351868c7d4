#!/usr/bin/env python3
"""Compare one model of the x86-64 and the arm64 build (docs/ARM.md).

    arm64_compare.py X86_DIR ARM64_DIR

Each folder holds what one build wrote for the same input, and is compared by
what it holds (the other folder must hold the same files); exits 1 when a check
fails, 2 when there is nothing to compare.

`contour model` (summary.txt: its standard output; normals.csv; mesh.obj):
- equal: every input vertex and its normal, bit for bit (our own arithmetic,
  with no fused multiply-add on either machine); the model's counts of nodes,
  pieces and constraints, and the cell;
- equal: the meshes' topology (both closed, manifold, of one Euler
  characteristic);
- within a distance: every vertex of each mesh lies within twice the
  remeshing error of the other mesh. Each is within that error of its own
  marching-cubes mesh, and the two marching-cubes meshes agree to about 1e-11
  of the diagonal; how meshoptimizer collapses edges within that error differs
  between the two machines (docs/ARM.md).

`model_probe` (model.txt, constraints.csv, field.csv):
- equal, bit for bit: the model's frame and statistics but its condition
  estimate, and every constraint (key, position, value);
- equal, bit for bit: the probe points;
- within FIELD_TOLERANCE times |f| + eps (eps: the off-surface constraints'
  distance) of each other: the field at every probe point. Eigen's arm64
  kernels fuse multiply-adds and block products differently, so the solve
  rounds differently, by up to the system's condition number times that.
"""
import csv
import math
import os
import re
import sys
from collections import defaultdict

# ModelPipelineOptions::simplify_error_fraction: the remeshed surface is within this fraction
# of the cell of the marching-cubes one.
SIMPLIFY_ERROR_FRACTION = 0.25
# The field on the two machines differs by at most this fraction of |f| + eps (eps: the
# off-surface constraints' distance, so that values near zero are not held to zero).
# Measured: 6e-8 with the dense solver, 1e-10 with the partition of unity (docs/ARM.md).
FIELD_TOLERANCE = 1e-6
SUMMARY = re.compile(r"model: (\d+) polylines, (\d+) nodes, (\d+) pieces, (\d+) pinned segments; "
                     r"(\d+) constraints; (\d+) triangles \(cell (\S+) m\)")


def read_summary(path):
    with open(path) as f:
        match = SUMMARY.search(f.read())
    if match is None:
        sys.exit(f"{path}: no 'model: ...' line")
    counts = dict(zip(("polylines", "nodes", "pieces", "pinned", "constraints"), map(int, match.groups()[:5])))
    return counts, float(match.group(7))


def read_normals(path):
    with open(path, newline="") as f:
        return [row for row in csv.DictReader(f)]


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                faces.append(tuple(int(token.split("/")[0]) - 1 for token in line.split()[1:4]))
    return vertices, faces


def topology(vertices, faces):
    """(closed and manifold, Euler characteristic): every directed edge once, each edge in two faces."""
    directed = defaultdict(int)
    for a, b, c in faces:
        for edge in ((a, b), (b, c), (c, a)):
            directed[edge] += 1
    closed = all(n == 1 and directed.get((b, a)) == 1 for (a, b), n in directed.items())
    used = {v for face in faces for v in face}
    return closed, len(used) - len(directed) // 2 + len(faces)


def sub(u, v):
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def point_triangle_distance(p, a, b, c):
    """Ericson, Real-Time Collision Detection 5.1.5: the closest point of triangle abc to p."""
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return math.dist(p, a)
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return math.dist(p, b)
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        t = d1 / (d1 - d3)
        return math.dist(p, (a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]))
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return math.dist(p, c)
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        t = d2 / (d2 - d6)
        return math.dist(p, (a[0] + t * ac[0], a[1] + t * ac[1], a[2] + t * ac[2]))
    va = d3 * d6 - d5 * d4
    if va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        t = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return math.dist(p, (b[0] + t * (c[0] - b[0]), b[1] + t * (c[1] - b[1]), b[2] + t * (c[2] - b[2])))
    denominator = va + vb + vc
    v, w = vb / denominator, vc / denominator
    return math.dist(p, tuple(a[k] + v * ab[k] + w * ac[k] for k in range(3)))


def farthest_vertex(from_vertices, to_vertices, to_faces, reach):
    """The largest distance from a vertex of one mesh to the surface of the other, exact up to
    `reach` (triangles are bucketed in cells of that size; beyond it, `math.inf`)."""
    def cell(p):
        return tuple(math.floor(x / reach) for x in p)

    buckets = defaultdict(list)
    for index, face in enumerate(to_faces):
        corners = [to_vertices[v] for v in face]
        low = cell([min(c[k] for c in corners) for k in range(3)])
        high = cell([max(c[k] for c in corners) for k in range(3)])
        for i in range(low[0], high[0] + 1):
            for j in range(low[1], high[1] + 1):
                for k in range(low[2], high[2] + 1):
                    buckets[(i, j, k)].append(index)
    farthest = 0.0
    for p in from_vertices:
        i, j, k = cell(p)
        candidates = {t for di in (-1, 0, 1) for dj in (-1, 0, 1) for dk in (-1, 0, 1)
                      for t in buckets.get((i + di, j + dj, k + dk), ())}
        nearest = min((point_triangle_distance(p, *(to_vertices[v] for v in to_faces[t])) for t in candidates),
                      default=math.inf)
        farthest = max(farthest, nearest if nearest <= reach else math.inf)
    return farthest


def all_equal(what, x86_rows, arm_rows):
    """Prints how many rows differ; true when both have the same rows."""
    differing = sum(a != b for a, b in zip(x86_rows, arm_rows))
    print(f"{what}: {len(x86_rows)} rows on x86-64, {len(arm_rows)} on arm64, {differing} differ (all must be equal)")
    return len(x86_rows) == len(arm_rows) and differing == 0


def compare_contour_model(x86_dir, arm_dir):
    ok = True
    x86_counts, x86_cell = read_summary(f"{x86_dir}/summary.txt")
    arm_counts, arm_cell = read_summary(f"{arm_dir}/summary.txt")
    print(f"model: {x86_counts} cell {x86_cell} m on x86-64; {arm_counts} cell {arm_cell} m on arm64")
    ok &= (x86_counts, x86_cell) == (arm_counts, arm_cell)

    ok &= all_equal("normals", read_normals(f"{x86_dir}/normals.csv"), read_normals(f"{arm_dir}/normals.csv"))

    x86_vertices, x86_faces = read_obj(f"{x86_dir}/mesh.obj")
    arm_vertices, arm_faces = read_obj(f"{arm_dir}/mesh.obj")
    x86_closed, x86_euler = topology(x86_vertices, x86_faces)
    arm_closed, arm_euler = topology(arm_vertices, arm_faces)
    print(f"mesh: {len(x86_vertices)} vertices, {len(x86_faces)} triangles, closed {x86_closed}, Euler {x86_euler}"
          f" on x86-64; {len(arm_vertices)} vertices, {len(arm_faces)} triangles, closed {arm_closed},"
          f" Euler {arm_euler} on arm64")
    ok &= x86_closed and arm_closed and x86_euler == arm_euler

    tolerance = 2 * SIMPLIFY_ERROR_FRACTION * x86_cell
    distance = max(farthest_vertex(x86_vertices, arm_vertices, arm_faces, 2 * tolerance),
                   farthest_vertex(arm_vertices, x86_vertices, x86_faces, 2 * tolerance))
    print(f"mesh: farthest vertex from the other mesh {distance:.3g} m (tolerance {tolerance:.3g} m:"
          f" twice the remeshing error)")
    ok &= distance <= tolerance
    return ok


def read_model_stats(path):
    with open(path) as f:
        return dict(line.split(" ", 1) for line in f.read().splitlines())


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def compare_probe(x86_dir, arm_dir):
    ok = True
    x86_stats = read_model_stats(f"{x86_dir}/model.txt")
    arm_stats = read_model_stats(f"{arm_dir}/model.txt")
    # The condition estimate comes from the factor itself: it rounds as the solve does.
    exact = {key: value for key, value in x86_stats.items() if key != "rcond"}
    differing_stats = sorted(key for key in exact if arm_stats.get(key) != exact[key])
    print(f"model_probe: {x86_stats['solver']}, {x86_stats['constraints']} constraints, rcond {x86_stats['rcond']}"
          f" on x86-64, {arm_stats.get('rcond')} on arm64; differing: {differing_stats or 'none'} (all but rcond"
          " must be equal)")
    ok &= not differing_stats and x86_stats.keys() == arm_stats.keys()

    # With their header row, which must match too.
    ok &= all_equal("constraints", read_rows(f"{x86_dir}/constraints.csv"), read_rows(f"{arm_dir}/constraints.csv"))

    x86_field = read_rows(f"{x86_dir}/field.csv")[1:]
    arm_field = read_rows(f"{arm_dir}/field.csv")[1:]
    moved = sum(a[:3] != b[:3] for a, b in zip(x86_field, arm_field))
    ok &= len(x86_field) == len(arm_field) and moved == 0
    eps = float(x86_stats["offset"])
    differences = [abs(float(a[3]) - float(b[3])) for a, b in zip(x86_field, arm_field)]
    relative = [d / (abs(float(a[3])) + eps) for d, a in zip(differences, x86_field)]
    grid = int(x86_stats["grid_points"])
    equal = sum(d == 0 for d in differences)
    print(f"field: {len(x86_field)} probe points ({grid} on a grid, {len(x86_field) - grid} at the constraints),"
          f" {moved} placed differently, {equal} values equal; largest difference on the grid"
          f" {max(differences[:grid], default=0):.3g} m, at the constraints {max(differences[grid:], default=0):.3g} m;"
          f" largest |difference| / (|f| + eps) {max(relative, default=0):.3g} (tolerance {FIELD_TOLERANCE:g},"
          f" eps {eps:.3g} m)")
    ok &= bool(relative) and max(relative) <= FIELD_TOLERANCE
    return ok


def main(x86_dir, arm_dir):
    parts = [(name, compare) for name, marker, compare in (("contour model", "summary.txt", compare_contour_model),
                                                           ("model_probe", "model.txt", compare_probe))
             if os.path.exists(f"{x86_dir}/{marker}")]
    if not parts:
        print(f"{x86_dir}: neither summary.txt (contour model) nor model.txt (model_probe)", file=sys.stderr)
        return 2
    ok = True
    for name, compare in parts:
        print(f"== {name}: {x86_dir} against {arm_dir}")
        ok &= compare(x86_dir, arm_dir)
    print("arm64 and x86-64 agree" if ok else "arm64 and x86-64 DIFFER beyond the tolerances")
    return 0 if ok else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
