#!/usr/bin/env bash
# The field-tablet app's frame times while a model update runs (issue 10, item 4).
#
#   tools/tablet_frame_times.sh [--build DIR] [--runs N] [--size WxH] [--scale S] [-- APP_OPTIONS...]
#
# Writes the demo project (contour_tablet_demo), runs its whole scripted session once
# under Xvfb with Mesa's software GL, then N times (default 3) reopens the project to
# time one update on the Model screen (the mesh drawn every frame), and again to time one
# on the Capture screen with the simulated camera's live preview (update_timed; each a
# fresh build: the app keeps its model only while it runs). Prints, per
# screen, the frame times pooled over the runs (median, p95, max), the interval between
# frame starts, the UI thread's own CPU time per frame, and the update's duration, with
# the machine's load. APP_OPTIONS go to contour_tablet (e.g. --update-nice 0 --update-threads 2).
# Needs xvfb-run and python3; the build needs CONTOUR_BUILD_APP and CONTOUR_BUILD_CAPTURE.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
build="$here/build"
runs=3
size=1280x800
scale=1
while [[ $# -gt 0 ]]; do
    case "$1" in
    --build) build=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --scale) scale=$2; shift 2 ;;
    --) shift; break ;;
    -h | --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tablet_frame_times.sh: unknown option $1" >&2; exit 2 ;;
    esac
done
app="$build/tablet_app/contour_tablet"
demo="$build/tablet_app/contour_tablet_demo"
for program in "$app" "$demo"; do
    [[ -x "$program" ]] || { echo "tablet_frame_times.sh: $program is not built" >&2; exit 1; }
done
command -v xvfb-run > /dev/null || { echo "tablet_frame_times.sh: needs xvfb-run (Debian package xvfb)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$demo" "$work/demo" > /dev/null

run_app() {  # SCRIPT [APP_OPTIONS...]: the app in a fresh Xvfb as big as the window
    local script=$1
    shift
    LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 ${size}x24" \
        "$app" --project "$work/p.db" --size "$size" --scale "$scale" "$@" \
        --script "$script" --screenshot-dir "$work/shots" > "$work/app.log" 2>&1 ||
        { cat "$work/app.log" >&2; echo "tablet_frame_times.sh: the app failed on $script" >&2; exit 1; }
}

run_app "$work/demo/session.script" "$@"  # builds the project and its first models
# Each timed update in an app of its own: a reopened project builds its model afresh, whereas
# a second update in the same app would find its kept model up to date and re-solve nothing.
for ((i = 1; i <= runs; i++)); do
    printf 'screen Model\nupdate_timed %s\n' "$work/model_$i.json" > "$work/timed.script"
    run_app "$work/timed.script" "$@"
    printf 'camera sim:%s\nscreen Capture\nupdate_timed %s\n' "$work/demo/photos" "$work/capture_$i.json" > "$work/timed.script"
    run_app "$work/timed.script" "$@"
done

commit=$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work" "$runs" "$size" "$scale" "$commit" "$(nproc)" "$(cut -d' ' -f1-3 /proc/loadavg)" <<'EOF'
import json, math, sys

work, runs, size, scale, commit, cores, load = sys.argv[1:8]
runs = int(runs)

def pct(values, p):  # nearest rank, as the app's own summary
    values = sorted(values)
    if not values:
        return float("nan")
    return values[min(len(values), max(1, math.ceil(p / 100 * len(values)))) - 1]

print(f"contour_tablet frame times during a model update: HEAD {commit}, {size} at scale {scale}, "
      f"{cores} cores, load average {load} (1, 5, 15 min) at the end")
runs_json = {}
for screen in ("model", "capture"):
    runs_json[screen] = [json.load(open(f"{work}/{screen}_{i}.json")) for i in range(1, runs + 1)]
first = runs_json["model"][0]
print(f"update: {first['update_threads']} threads at nice {first['worker_nice']}")
print(f"{'screen':8} {'runs':>4} {'frames':>6} {'update s (median)':>17}  "
      f"{'frame ms median/p95/max':>24}  {'interval ms median/p95/max':>27}  {'UI CPU ms median/p95':>21}")
for screen, docs in runs_json.items():
    frame = [v for d in docs for v in d["frame_ms"]["each"]]
    interval = [v for d in docs for v in d["interval_ms"]["each"]]
    cpu = [v for d in docs for v in d["ui_cpu_ms"]["each"]]
    update = pct([d["update_seconds"] for d in docs], 50)
    print(f"{screen:8} {len(docs):>4} {len(frame):>6} {update:>17.2f}  "
          f"{pct(frame, 50):>8.1f} {pct(frame, 95):>7.1f} {pct(frame, 100):>7.1f}  "
          f"{pct(interval, 50):>9.1f} {pct(interval, 95):>8.1f} {pct(interval, 100):>8.1f}  "
          f"{pct(cpu, 50):>10.1f} {pct(cpu, 95):>10.1f}")
EOF
