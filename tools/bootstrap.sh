#!/usr/bin/env bash
# One-command set-up on a fresh Debian 12 (bookworm) machine, as root.
#
#   bash tools/bootstrap.sh demo   install dependencies, build, run the main job on the bundled demo
#   bash tools/bootstrap.sh test   install dependencies, build, run every test (plain, ASan+UBSan, arm64 under qemu)
#   bash tools/bootstrap.sh deps   install dependencies only
#
# Idempotent: packages already installed are not touched, builds are incremental
# (Ninja + ccache). Build logs go to build*/bootstrap-*.log and are shown on failure.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-}
# Paths below the checkout are hashed relative to it, so a fresh clone in
# another folder (as CI makes) still hits the compiler cache.
export CCACHE_BASEDIR="$root"
jobs=$(nproc 2>/dev/null || echo 2)

say() { printf '== %s\n' "$*"; }
fail() { printf 'bootstrap: %s\n' "$*" >&2; exit 1; }

install_dependencies() {
    local wanted missing=()
    wanted=$(grep -v '^[[:space:]]*#' "$root/tools/debian-packages.txt" | grep -v '^[[:space:]]*$')
    for package in $wanted; do
        dpkg-query -W -f='${db:Status-Abbrev}' "$package" 2>/dev/null | grep -q '^ii' || missing+=("$package")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        say "dependencies: all $(echo "$wanted" | wc -w) Debian packages present"
        return
    fi
    [ "$(id -u)" -eq 0 ] || fail "missing packages (${missing[*]}): run as root so apt-get can install them"
    say "dependencies: installing ${#missing[@]} Debian packages (${missing[*]})"
    local log=/tmp/contour-apt.log
    export DEBIAN_FRONTEND=noninteractive
    if ! { apt-get update -qq && apt-get install -y -qq "${missing[@]}"; } >"$log" 2>&1; then
        tail -n 40 "$log" >&2
        fail "apt-get failed (full log: $log)"
    fi
}

# run_logged LOG COMMAND...: quiet unless it fails.
run_logged() {
    local log=$1
    shift
    if ! "$@" >>"$log" 2>&1; then
        tail -n 60 "$log" >&2
        fail "failed: $* (full log: $log)"
    fi
}

# build DIR [cmake options...] -- [targets...]
build() {
    local dir=$1
    shift
    local options=() targets=()
    while [ $# -gt 0 ] && [ "$1" != "--" ]; do options+=("$1"); shift; done
    [ $# -gt 0 ] && shift
    targets=("$@")
    mkdir -p "$dir"
    local log="$dir/bootstrap-build.log"
    : >"$log"
    run_logged "$log" cmake -S "$root" -B "$dir" -G Ninja "${options[@]}"
    if [ ${#targets[@]} -gt 0 ]; then
        run_logged "$log" cmake --build "$dir" --parallel "$jobs" --target "${targets[@]}"
    else
        run_logged "$log" cmake --build "$dir" --parallel "$jobs"
    fi
    say "built $dir ($(grep -c '^\[' "$log" || true) build steps)"
}

run_tests() {
    local dir=$1
    shift
    say "testing $dir"
    (cd "$dir" && ctest --output-on-failure --parallel "$jobs" --timeout 900 "$@")
}

case "$mode" in
deps)
    install_dependencies
    ;;
demo)
    install_dependencies
    build "$root/build" -DCMAKE_BUILD_TYPE=Release -- contour contour_demo_cli
    bash "$root/tools/demo/run_demo.sh" "$root/build" "$root/demo-output"
    ;;
test)
    install_dependencies
    build "$root/build" -DCMAKE_BUILD_TYPE=Release -DCONTOUR_WARNINGS_AS_ERRORS=ON
    run_tests "$root/build"
    # Sanitizers: the same tests under ASan + UBSan, no recovery, optimised (-O2 -g)
    # so that the geometry-heavy tests stay within the CI budget. Left out: the
    # package test (it installs and links a consumer without the sanitizer
    # runtime) and the per-body surface-quality measurements of tests/pipeline
    # and of the Hermite comparison (pure numerics over code the model and mesh
    # tests already run under the sanitizers; 2 to 9 minutes each there).
    # SolversAgree and the other Hermite tests stay. The tablet app's scripted
    # session runs at one screen size here (the 1920x1200 run at scale 1.5 draws
    # the same screens through the same code, 70 s under the sanitizers).
    # Built with clang so that the libFuzzer harnesses (fuzz.*: a few seconds of
    # fuzzing each, then the past crashes) come from this same build. Warnings are
    # errors in the build above only.
    build "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCONTOUR_SANITIZE=ON -DCONTOUR_BUILD_BENCH=OFF \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCONTOUR_BUILD_FUZZERS=ON
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        run_tests "$root/build-asan" --exclude-regex '^package\.|^pipeline\.Bodies/(Pipeline|ModelOnTrueNormals)\.|^model\.HermiteLenses/|^tablet_app\.TabletSizes/.*/1920x1200'
    # arm64: cross-built and run under qemu, the CI subset (docs/ARM.md: which tests, how long).
    bash "$root/tools/build_arm64.sh" ci
    say "all tests passed (plain, ASan+UBSan and arm64 builds)"
    ;;
*)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
