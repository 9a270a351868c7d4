#!/usr/bin/env bash
# Regenerates docs/BENCHMARKS.md and its figures (docs/bench/*.png): builds the
# benchmarks (Release), runs every bench_* program with JSON output, then table1
# (the paper's Table 1 on the synthetic cases) and, where CGAL was found,
# poisson_compare (PCA + MST + Poisson on the same cases), and writes the tables
# and plots with the machine and commit that produced them.
#   bash tools/bench/run_benchmarks.sh [BUILD_DIR]
# Run it on a quiet machine: figures from a loaded one say so (load average).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build-bench}
results=$(mktemp -d)
# What is measured is what gets built now: the commit (and whether the tree differs from it) is
# recorded before the build, the machine's load after it, just before the first benchmark.
commit=$(git -C "$root" rev-parse --short HEAD)
if [ -n "$(git -C "$root" status --porcelain --untracked-files=no -- . ':(exclude)docs/BENCHMARKS.md' ':(exclude)docs/bench')" ]; then
    commit="$commit (with uncommitted changes)"
fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCONTOUR_BUILD_BENCH=ON \
    -DCONTOUR_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" >/dev/null
load_before=$(cut -d' ' -f1 /proc/loadavg)
for bench in "$build"/tools/bench/bench_*; do
    [ -x "$bench" ] || continue
    name=$(basename "$bench")
    echo "running $name" >&2
    "$bench" --benchmark_format=json --benchmark_out="$results/$name.json" --benchmark_out_format=json \
        --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >/dev/null
done
echo "running table1" >&2
"$build/tools/bench/table1" >"$results/table1.json"
if [ -x "$build/tools/bench/poisson_compare" ]; then
    echo "running poisson_compare" >&2
    "$build/tools/bench/poisson_compare" >"$results/poisson_compare.json"
fi
printf '{"source": "%s", "load_before": %s, "load_after": %s}\n' "$commit" "$load_before" \
    "$(cut -d' ' -f1 /proc/loadavg)" >"$results/run.json"
# Debian's python3, which python3-matplotlib belongs to (a python3 earlier on PATH may lack it).
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" "$root/tools/bench/report.py" "$results" "$root" > "$root/docs/BENCHMARKS.md"
echo "wrote docs/BENCHMARKS.md and docs/bench/" >&2
