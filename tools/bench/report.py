#!/usr/bin/env python3
"""Turns the benchmark JSON files into docs/BENCHMARKS.md and its figures in docs/bench/.

usage: report.py RESULTS_DIR SOURCE_ROOT > docs/BENCHMARKS.md
RESULTS_DIR holds the Google Benchmark files (bench_*.json), table1.json (the paper's Table 1
on the synthetic cases, tools/bench/table1.cpp) and, where CGAL was found, poisson_compare.json
(tools/bench/poisson_compare.cpp). The targets and their context come from TARGETS below; every
Google Benchmark figure is a median of repetitions, measured on the machine and commit named at
the top, and every figure and plot names them too.
"""
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# (benchmark name prefix, what it answers, the target it is held to)
TARGETS = [
    ("BM_normals_paper_size", "normals at the paper's size (38-76 nodes, 63-123 pieces)", "<= 0.1 ms on one core"),
    ("BM_normals_scaling", "normals, growth with the node count", "near-linear; 100 000 nodes < 1 s"),
    ("BM_normals_repin_10k/read_result:0", "re-estimation after one pin, 10 000-node network", "< 1 ms"),
    ("BM_normals_repin_10k/read_result:1", "the same, plus reading every normal back", "(context)"),
    ("BM_pipeline_paper_size", "normals + solve + mesh + remesh at the paper's size, cell 1/150 of the diagonal",
     "<= 0.5 s"),
    ("BM_pipeline_ten_times_sections", "the same vein cut sqrt(10) times denser: ten times the pieces", "<= 5 s"),
    ("BM_pipeline_ten_times", "the same with ten times the data (the demo's drift windows)", "<= 5 s"),
    ("BM_model_add_section_one_thread", "the same update on one thread", "<= 20 % of BM_model_rebuild_one_thread"),
    ("BM_model_add_section", "the implicit model after adding one section", "<= 20 % of BM_model_rebuild"),
    ("BM_model_add_sketch_ten_times", "the model of the demo's drift windows after adding one round's sketch",
     "<= 20 % of BM_model_rebuild_ten_times"),
    ("BM_model_update_new_normals", "the model after that section with every normal re-estimated "
     "(what ct_model_update solves)", "(context: against BM_model_rebuild_new_normals)"),
    ("BM_model_rebuild_ten_times", "the drift windows' model rebuilt from scratch", "(context)"),
    ("BM_model_rebuild_new_normals", "the re-estimated model rebuilt from scratch", "(context)"),
    ("BM_model_rebuild_one_thread", "the same rebuild on one thread", "(context)"),
    ("BM_model_rebuild", "the implicit model rebuilt from scratch, in the updated model's frame", "(context)"),
    ("BM_vectorize_photo", "a whole 12 MP photo to polylines", "<= 0.5 s"),
    ("BM_decode_and_vectorize", "the same from the JPEG bytes", "(context)"),
    ("BM_thinning_ours", "thinning a 12 MP page", ">= 10x faster than BM_thinning_ximgproc"),
    ("BM_thinning_ximgproc", "OpenCV 4.6 ximgproc::thinning on the same page", "(baseline)"),
]


def run_facts(results_dir):
    """The commit and load as run_benchmarks.sh found them before it built anything: the tree may
    change while the benchmarks run, and the run's own threads raise the load it ends with."""
    facts = load(results_dir, "run.json") or {}
    return facts.get("source"), facts.get("load_before"), facts.get("load_after")


def machine(load_before=None, load_after=None):
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = load_after if load_after is not None else os.getloadavg()[0]
    before = f"load average {load_before:.1f} before the benchmarks, " if load_before is not None else ""
    return f"{model}, {os.cpu_count()} cores, {before}load average {load:.1f} when the run ended"


def commit(root):
    try:
        out = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        # The report itself is being written while this runs: it does not make the tree dirty.
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no", "--", ".",
                                ":(exclude)docs/BENCHMARKS.md"], capture_output=True, text=True).stdout.strip()
        return out.stdout.strip() + (" (with uncommitted changes)" if dirty else "")
    except OSError:
        return "unknown"


def cpu_model():
    return machine().split(",")[0]


def load(results_dir, name):
    path = os.path.join(results_dir, name)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def stamp(figure, source):
    """Every figure says which machine and which commit produced it."""
    figure.text(0.01, 0.005, f"{cpu_model()}, {os.cpu_count()} cores; commit {source}", fontsize=7, color="0.35")


def scaling_plots(table1, benchmarks, root, source):
    """normals time vs nodes, model + mesh time vs constraints: docs/bench/*.png, returns their names."""
    out_dir = os.path.join(root, "docs", "bench")
    os.makedirs(out_dir, exist_ok=True)
    names = []

    figure, axes = plt.subplots(figsize=(6.4, 4.4))
    grid = sorted((c["nodes"], wall) for name, wall, _, c in benchmarks
                  if name.startswith("BM_normals_scaling") and "nodes" in c)
    if grid:
        axes.plot([n for n, _ in grid], [t / 1e9 for _, t in grid], "o-",
                  label="lens sections, growing mine (BM_normals_scaling)")
    points = table1.get("scaling", []) if table1 else []
    if points:
        axes.plot([p["nodes"] for p in points], [p["normals_s"] for p in points], "s-",
                  label="ellipsoidal lens, denser levels and cross-cuts (table1)")
    if grid or points:
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("intersection nodes")
        axes.set_ylabel("normal estimation, s (wall)")
        axes.set_title("Cross-contour normals: time against nodes")
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=8)
        stamp(figure, source)
        figure.tight_layout(rect=(0, 0.03, 1, 1))
        figure.savefig(os.path.join(out_dir, "normals_scaling.png"), dpi=110)
        names.append("normals_scaling.png")
    plt.close(figure)

    figure, axes = plt.subplots(figsize=(6.4, 4.4))
    if points:
        axes.plot([p["constraints"] for p in points], [p["model_mesh_s"] for p in points], "s-",
                  label="solve + marching cubes + remesh (table1)")
    solve = sorted((c["constraints"], wall) for name, wall, _, c in benchmarks
                   if name.startswith("BM_solve_partition") and "constraints" in c)
    if solve:
        axes.plot([n for n, _ in solve], [t / 1e9 for _, t in solve], "o--",
                  label="RBF solve alone, partition of unity (BM_solve_partition)")
    if points or solve:
        axes.set_xscale("log")
        axes.set_yscale("log")
        axes.set_xlabel("RBF constraints")
        axes.set_ylabel("s (wall)")
        axes.set_title("Implicit model and mesh: time against constraints")
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=8)
        stamp(figure, source)
        figure.tight_layout(rect=(0, 0.03, 1, 1))
        figure.savefig(os.path.join(out_dir, "model_mesh_scaling.png"), dpi=110)
        names.append("model_mesh_scaling.png")
    plt.close(figure)
    return names


def print_table1(table1):
    print("## The paper's Table 1 on the synthetic cases\n")
    print("`tools/bench/table1` on tools/synth's bodies sliced like a mine (5 cm digitising noise). Each case runs "
          "in a child process of its own. Columns as in the paper: N_pt intersection nodes, N_pl polyline pieces "
          "(graph edges; the input polylines in brackets), N_se pinned segments, T_ne the normal estimation "
          "without pins (median of 5), T_de the re-estimation after the pins (the paper's \"normal dynamic "
          "estimation\": the N_se incremental pins, median of 4), then the model + mesh stage (RBF solve, "
          "marching cubes at 1/150 of the diagonal, remeshing) and T_to the whole pipeline with the pins "
          "(medians of 3); all wall times. Hausdorff: between the model on the pinned normals and the model on the paper's "
          "\"standard PCA\" normals (`NormalMethod::standard_pca`), whole meshes, in % of the data's "
          "bounding-box diagonal (Min: the nearest vertex of either to the other surface). Pins: the top "
          "three suggestions in turn (the middle of the longest unpinned arc where nothing is suggested), "
          "each confirmed or turned as the true normal says. Peak memory: the child's resident high-water "
          "mark (getrusage) right after the pinned pipeline; the process held the \"before\" figure "
          "(program + input) when it started.\n")
    print("| case | layout | N_pt | N_pl (lines) | N_se | T_ne ms | T_de ms | model + mesh s | T_to s | "
          "Hausdorff min / max / RMS % | constraints | peak MiB (before) |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|")
    for c in table1["cases"]:
        h = c["hausdorff_vs_standard_pca"]
        print(f"| {c['name']} | {c['layout']} | {c['N_pt']} | {c['N_pl']} ({c['polylines']}) | {c['N_se']} | "
              f"{c['T_ne_ms']:.2f} | {c['T_de_ms']:.3f} | {c['T_model_mesh_s']:.2f} | {c['T_to_s']:.2f} | "
              f"{h['min_pct']:.2f} / {h['max_pct']:.2f} / {h['rms_pct']:.2f} | {c['constraints']:,} | "
              f"{c['peak_rss_MiB']:.0f} ({c['rss_before_MiB']:.0f}) |")
    print("\nThe paper (i7-8700, 3.7 GHz): N_pt 38-76, N_pl 63-123, N_se 2-4, T_ne ~1 ms, T_to 2-6.5 s, "
          "Hausdorff max 0.59-4.86 %, RMS 0.06-0.74 %.\n")
    print("### Accuracy against the true surfaces\n")
    print("Normals: the share of vertices within 15 degrees of the true outward normal, and on the outward side "
          "(within 90). Surfaces: both the model and the true surface clipped to the data's box in the drives' "
          "frame, each measured against the whole of the other (as tests/pipeline does), in % of the diagonal.\n")
    print("| case | normals: ours, no pins | ours, pinned | standard PCA | surface RMS / Hausdorff %: ours, "
          "pinned | standard PCA |")
    print("|---|---|---|---|---|---|")
    for c in table1["cases"]:
        t = c["truth"]
        u, p, s = t["unpinned_normals"], t["pinned"], t["standard_pca"]
        print(f"| {c['name']} | {u['within_15_deg']:.3f} / {u['outward']:.3f} | "
              f"{p['within_15_deg']:.3f} / {p['outward']:.3f} | {s['within_15_deg']:.3f} / {s['outward']:.3f} | "
              f"{p['rms_pct']:.2f} / {p['hausdorff_pct']:.2f} | {s['rms_pct']:.2f} / {s['hausdorff_pct']:.2f} |")
    print("\n(normals: within 15 degrees / outward)\n")


def print_poisson(poisson, table1):
    print("## Against the usual route: PCA + MST orientation + Poisson (CGAL)\n")
    print(f"`tools/bench/poisson_compare` (CGAL {poisson.get('cgal', '?')}, Debian's libcgal-dev) on the same "
          "cases: the polylines' vertices as a point cloud, `CGAL::pca_estimate_normals` (18 neighbours), "
          "`CGAL::mst_orient_normals` (18), `CGAL::poisson_surface_reconstruction_delaunay` at the average "
          "spacing (6 neighbours); points the tree leaves unoriented stay out of the surface, as CGAL's example "
          "does. Measured exactly as ours: normals within 15 degrees / outward over every vertex, surface "
          "error against the truth where the data reach, % of the diagonal; time of the three steps, one run. "
          "Ours: the pinned pipeline of the table above (T_to, median of 3). `mst_orient_normals` seeds the whole "
          "cloud's sign at the point of largest z, pointed up, so a body can come out entirely inward (within 15 "
          "degrees near 0); Poisson's surface then still lies near the points. Where the tree flips only part of "
          "a cloud, the surface folds.\n")
    ours = {c["name"]: c for c in (table1 or {}).get("cases", [])}
    print("| case | points | normals: ours | CGAL (unoriented) | surface RMS / Hausdorff %: ours | CGAL | "
          "time s: ours | CGAL (PCA + MST + Poisson) |")
    print("|---|---:|---|---|---|---|---:|---|")
    for c in poisson["cases"]:
        o = ours.get(c["name"])
        mine = o["truth"]["pinned"] if o else None
        ours_normals = f"{mine['within_15_deg']:.3f} / {mine['outward']:.3f}" if mine else "-"
        ours_surface = f"{mine['rms_pct']:.2f} / {mine['hausdorff_pct']:.2f}" if mine else "-"
        ours_time = f"{o['T_to_s']:.2f}" if o else "-"
        if "failed" in c:
            oriented = f"{c['within_15_deg']:.3f} / {c['outward']:.3f} ({c['unoriented']}); " if "outward" in c else ""
            print(f"| {c['name']} | {c['points']:,} | {ours_normals} | {oriented}Poisson failed: {c['failed']} | "
                  f"{ours_surface} | - | {ours_time} | - |")
            continue
        print(f"| {c['name']} | {c['points']:,} | {ours_normals} | {c['within_15_deg']:.3f} / {c['outward']:.3f} "
              f"({c['unoriented']}) | {ours_surface} | {c['rms_pct']:.2f} / {c['hausdorff_pct']:.2f} | {ours_time} | "
              f"{c['total_s']:.2f} ({c['pca_s']:.3f} + {c['orient_s']:.3f} + {c['poisson_s']:.2f}) |")
    print()


def fmt_time(ns):
    if ns >= 1e9:
        return f"{ns / 1e9:.2f} s"
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.1f} us"
    return f"{ns:.0f} ns"


def to_ns(value, unit):
    return value * {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]


# (update, rebuild it is held against): their wall times come from the same run.
UPDATE_PAIRS = [
    ("BM_model_add_section", "BM_model_rebuild"),
    ("BM_model_add_section_one_thread", "BM_model_rebuild_one_thread"),
    ("BM_model_add_sketch_ten_times", "BM_model_rebuild_ten_times"),
    ("BM_model_update_new_normals", "BM_model_rebuild_new_normals"),
]


def print_update_ratios(rows):
    walls = {name.split("/")[0]: wall for name, wall, _, _ in rows}
    lines = [f"- `{u}` / `{r}`: {100 * walls[u] / walls[r]:.1f} %" for u, r in UPDATE_PAIRS if u in walls and r in walls]
    if lines:
        print("\nUpdates against rebuilds (wall times of the rows above; target 20 % for an added section or sketch):\n")
        print("\n".join(lines))


def main():
    results_dir, root = sys.argv[1], sys.argv[2]
    rows = []
    for name in sorted(n for n in os.listdir(results_dir) if n.startswith("bench_") and n.endswith(".json")):
        with open(os.path.join(results_dir, name)) as f:
            data = json.load(f)
        for b in data["benchmarks"]:
            if b.get("aggregate_name", "median") != "median":
                continue
            counters = {k: v for k, v in b.items()
                        if k in ("nodes", "pieces", "polylines", "constraints", "triangles", "megapixels",
                                 "peak_rss_MiB")}
            rows.append((b["run_name"] if "run_name" in b else b["name"], to_ns(b["real_time"], b["time_unit"]),
                         to_ns(b["cpu_time"], b["time_unit"]), counters))
    recorded_source, load_before, load_after = run_facts(results_dir)
    source = recorded_source or commit(root)
    table1 = load(results_dir, "table1.json")
    poisson = load(results_dir, "poisson_compare.json")
    plots = scaling_plots(table1, rows, root, source)
    print("# Benchmarks\n")
    print("Regenerated by `bash tools/bench/run_benchmarks.sh`; do not edit by hand. Every table and figure below "
          "comes from this one run:\n")
    print(f"- machine: {machine(load_before, load_after)}")
    print(f"- commit: {source}")
    # Other work shows in the load before the run; at its end the load includes the run's own threads.
    shared_load = load_before if load_before is not None else os.getloadavg()[0]
    if shared_load > 0.5 * (os.cpu_count() or 1):
        print("- the machine was shared with other work during the run: times are upper bounds of a quiet "
              "machine's")
    print()
    if table1:
        print_table1(table1)
    if poisson:
        print_poisson(poisson, table1)
        missing = [c["name"] for c in table1["cases"] if c["name"] not in {p["name"] for p in poisson["cases"]}] \
            if table1 else []
        if missing:
            print(f"Not compared with CGAL in this run: {', '.join(missing)}.\n")
    else:
        print("(CGAL was not found when this was built: no comparison with PCA + MST + Poisson.)\n")
    if plots:
        print("## Scaling\n")
        print("Normal estimation against intersection nodes, and the model + mesh stage against RBF constraints "
              "(wall time; the figures name machine and commit).\n")
        for name in plots:
            print(f"![{name}](bench/{name})\n")
    print("## Google Benchmark programs\n")
    print("Medians of three repetitions.\n")
    print("| benchmark | wall | cpu | size | target |")
    print("|---|---:|---:|---|---|")
    for name, wall, cpu, counters in rows:
        target = next((t for prefix, _, t in TARGETS if name.startswith(prefix)), "")
        size = ", ".join(f"{k} {v:,.1f}" if k == "megapixels" else f"{k} {v:,.0f}" for k, v in counters.items())
        print(f"| `{name}` | {fmt_time(wall)} | {fmt_time(cpu)} | {size} | {target} |")
    print_update_ratios(rows)
    print("\nWhat each row answers:\n")
    for prefix, what, target in TARGETS:
        print(f"- `{prefix}`: {what} (target {target}).")
    print("\n## Measured elsewhere\n")
    print("Figures that need their own set-up, each with the machine and commit it came from:\n")
    print("- the tablet app's frame times during a model update (scripted `update_timed`, Xvfb + Mesa): "
          "docs/TABLET_APP.md;")
    print("- the update's cost against a rebuild in instructions, and the memory its kept factors take: "
          "docs/MODEL_QUALITY.md (\"Updates\");")
    print("- the arm64 build and test times under qemu, cold and warm: docs/ARM.md.")


if __name__ == "__main__":
    main()
