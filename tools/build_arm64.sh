#!/usr/bin/env bash
# Cross-build libcontour for 64-bit ARM (aarch64) and run its tests under qemu
# (issue 11; docs/ARM.md). Debian 12 (bookworm), as root for the installs.
#
#   bash tools/build_arm64.sh          install, build everything, run the core and C ABI tests,
#                                      compare models with the x86-64 build
#   bash tools/build_arm64.sh ci       the CI subset: build and run the tests of CI_PREFIXES only
#   bash tools/build_arm64.sh sysroot  install the host tools and make the arm64 sysroot only
#
# CONTOUR_ARM64_SYSROOT (default /var/cache/contour/sysroot-arm64) and
# CONTOUR_ARM64_BUILD (default <checkout>/build-arm64) move the two folders.
# Idempotent: the sysroot is remade only when tools/debian-packages-arm64.txt
# changes; builds are incremental (Ninja + ccache).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-all}
list="$root/tools/debian-packages-arm64.txt"
sysroot=${CONTOUR_ARM64_SYSROOT:-/var/cache/contour/sysroot-arm64}
build=${CONTOUR_ARM64_BUILD:-$root/build-arm64}
jobs=$(nproc 2>/dev/null || echo 2)
export CCACHE_BASEDIR="$root"

# The tests run under qemu: the core's layers and the C ABI (docs/ARM.md).
ALL_PREFIXES='core|io|normals|model|mesh|georef|vectorize|synth|pipeline|capi|capture'
# CI: every core and C ABI prefix but pipeline (docs/ARM.md: which tests are in and out, and the
# time of each set), and the programs those tests run.
CI_PREFIXES='core|io|normals|model|mesh|georef|vectorize|capi'
CI_TARGETS='contour_capi capi_smoke core_tests io_tests normals_tests model_tests hermite_tests mesh_tests georef_tests vectorize_tests
    capi_model_tests'
# Left to the full run: the eleven whole-body solves that take 35 s to 1.7 min each under qemu
# (the dense solver on every update, the big bodies, the shared data's largest loop), and the two
# Hermite comparisons (four dense fits and eight surface distances each). The same suites run in
# CI on the partition of unity and on the smaller bodies, the Hermite fit on its own tests.
CI_EXCLUDED='^model\.(Solvers/RbfUpdates\.[A-Za-z]+/dense'
CI_EXCLUDED+='|RbfModel\.(TheThreadCountChangesNoValue|MineGridCoordinatesGiveTheSameSurfaceAsTheOrigin'
CI_EXCLUDED+='|RecoversAnEllipsoidSampledLikeAMine|PartitionOfUnityAgreesWithTheDenseSolution)'
CI_EXCLUDED+='|Files/OrexData\.ThePartitionOfUnityAgreesWithTheDenseSolution/Heart'
CI_EXCLUDED+='|HermiteLenses/HermiteVersusOffSurface\.[A-Za-z]+/[a-z_]+)( |$)'
# What qemu-user cannot do here, each with its reason in docs/ARM.md: start
# another arm64 program (no binfmt_misc), or load the arm64 library into the
# build machine's Python; the ABI baseline describes the x86-64 library.
EXCLUDED='^capi\.(python_binding|example_model_from_sections|abi_matches_baseline)$'
EXCLUDED+='|^georef\.GeorefCommand\.|^vectorize\.(VectorizeCommand|SketchsimWrite)\.|^capture\.CaptureCommand\.'
# The full run takes each pipeline suite once, on bent_lens (the smallest body, about 5 min each under qemu):
# the other bodies run the same code on other shapes (5 to 17 min each) and are checked on x86-64.
# CONTOUR_ARM64_ALL_BODIES=1 runs them all.
PIPELINE_OTHER_BODIES='^pipeline\..*/(ellipsoidal_lens|folded_vein|merged_lenses|thin_steep_tabular)( |$)'
[ "${CONTOUR_ARM64_ALL_BODIES:-0}" = 1 ] && PIPELINE_OTHER_BODIES=''

say() { printf '== arm64: %s (%s s)\n' "$*" "$SECONDS"; }
fail() { printf 'build_arm64: %s\n' "$*" >&2; exit 1; }

# packages KIND: the packages of one kind in the list.
packages() { awk -v kind="$1" '$1 == kind { print $2 }' "$list"; }

install_host_tools() {
    local missing=()
    for package in $(packages host) cmake ninja-build ccache; do
        dpkg-query -W -f='${db:Status-Abbrev}' "$package" 2>/dev/null | grep -q '^ii' || missing+=("$package")
    done
    [ ${#missing[@]} -eq 0 ] && return
    [ "$(id -u)" -eq 0 ] || fail "missing packages (${missing[*]}): run as root so apt-get can install them"
    say "installing ${missing[*]}"
    local log=/tmp/contour-arm64-apt.log
    if ! { DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
           DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"; } >"$log" 2>&1; then
        tail -n 40 "$log" >&2
        fail "apt-get failed (full log: $log)"
    fi
}

# The sysroot is made with apt-get alone, from the build machine's own Debian
# sources but for arm64 and with an empty package database: it resolves the
# dependencies, downloads, and each archive is unpacked (no maintainer script
# runs, nothing is installed on the build machine).
make_sysroot() {
    local stamp
    stamp=$(sha256sum "$list" | cut -d' ' -f1)
    if [ -f "$sysroot/.contour-sysroot" ] && [ "$(cat "$sysroot/.contour-sysroot")" = "$stamp" ]; then
        return
    fi
    [ "$(id -u)" -eq 0 ] || fail "no arm64 sysroot at $sysroot: run as root to make it"
    say "making the sysroot $sysroot"
    local new="$sysroot.new" state="$sysroot.apt" log=/tmp/contour-arm64-sysroot.log
    rm -rf "$new" "$state"
    mkdir -p "$new" "$state/lists/partial" "$state/archives/partial" "$state/headers" "$state/parts" "$state/preferences"
    : >"$state/status"
    cat >"$state/apt.conf" <<EOF
APT::Architecture "arm64";
APT::Architectures { "arm64"; };
APT::Install-Recommends "false";
Dir::State::Lists "$state/lists/";
Dir::State::status "$state/status";
Dir::Cache "$state/cache/";
Dir::Cache::archives "$state/archives/";
Dir::Etc::parts "$state/parts/";
Dir::Etc::preferencesparts "$state/preferences/";
EOF
    local apt=(env APT_CONFIG="$state/apt.conf" DEBIAN_FRONTEND=noninteractive apt-get -q -y)
    # shellcheck disable=SC2046  # one word per package
    if ! { "${apt[@]}" update &&
           "${apt[@]}" install --download-only $(packages sysroot) &&
           (cd "$state/headers" && "${apt[@]}" download $(packages headers)); } >"$log" 2>&1; then
        tail -n 40 "$log" >&2
        fail "apt-get failed for the sysroot (full log: $log)"
    fi
    for archive in "$state"/archives/*.deb "$state"/headers/*.deb; do
        dpkg-deb --extract "$archive" "$new"
    done
    rm -rf "$new/usr/share/doc" "$new/usr/share/man" "$new/usr/share/locale"
    # update-alternatives would link these; the loader and the linker look for them here.
    for alternative in blas/libblas.so.3 lapack/liblapack.so.3; do
        [ -e "$new/usr/lib/aarch64-linux-gnu/$alternative" ] &&
            ln -sfn "$alternative" "$new/usr/lib/aarch64-linux-gnu/$(basename "$alternative")"
    done
    echo "$stamp" >"$new/.contour-sysroot"
    rm -rf "$sysroot" "$state"
    mv "$new" "$sysroot"
    say "sysroot ready ($(du -sh "$sysroot" | cut -f1))"
}

configure() {
    local log="$build/build-arm64.log"
    mkdir -p "$build"
    : >"$log"
    if ! cmake -S "$root" -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$root/toolchains/aarch64-linux-gnu.cmake" \
            -DCONTOUR_ARM64_SYSROOT="$sysroot" -DCMAKE_BUILD_TYPE=Release -DCONTOUR_WARNINGS_AS_ERRORS=ON \
            -DCONTOUR_BUILD_BENCH=OFF >>"$log" 2>&1; then
        tail -n 60 "$log" >&2
        fail "configure failed (full log: $log)"
    fi
}

# build_targets TARGET...: no target builds everything.
build_targets() {
    local log="$build/build-arm64.log"
    local targets=()
    [ $# -gt 0 ] && targets=(--target "$@")
    if ! cmake --build "$build" --parallel "$jobs" "${targets[@]}" >>"$log" 2>&1; then
        tail -n 60 "$log" >&2
        fail "build failed (full log: $log)"
    fi
    say "built ${*:-everything} in $build"
}

# run_tests PREFIXES [EXTRA_EXCLUDED]
run_tests() {
    local prefixes=$1 excluded=$EXCLUDED${2:+|$2}
    say "testing ^($prefixes)\\. under qemu-aarch64"
    (cd "$build" && ctest --output-on-failure --parallel "$jobs" --timeout 1800 \
        --tests-regex "^($prefixes)\\." --exclude-regex "$excluded")
}

# The same models on both machines, compared by tools/arm64_compare.py (docs/ARM.md):
# `contour model` of the x86-64 and the arm64 build (under qemu) on one set of sections (equal
# normals and topology, meshes within twice the remeshing error), and model_probe's constraints
# (equal) and field values (within a relative 1e-6) for the partition of unity on those sections
# and the dense solver on another body.
compare_with_x86() {
    local x86="$build/x86-64" out="$build/compare" log="$build/build-arm64.log"
    say "comparing the models of the x86-64 and the arm64 build"
    if ! { cmake -S "$root" -B "$x86" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCONTOUR_BUILD_TESTS=OFF \
               -DCONTOUR_BUILD_BENCH=OFF -DCONTOUR_BUILD_CAPTURE=OFF -DCONTOUR_BUILD_APP=OFF &&
           cmake --build "$x86" --parallel "$jobs" --target contour make_sections model_probe; } >>"$log" 2>&1; then
        tail -n 60 "$log" >&2
        fail "x86-64 build for the comparison failed (full log: $log)"
    fi
    rm -rf "$out"
    mkdir -p "$out"
    local arm=(qemu-aarch64-static -L "$sysroot")
    "$x86/tools/demo/make_sections" ellipsoidal_lens "$out/lens.csv" >/dev/null
    "$x86/tools/demo/make_sections" bent_lens "$out/bent_lens.csv" >/dev/null
    local failed=0
    for machine in x86-64 arm64; do
        local dir=$build run=("${arm[@]}")
        if [ "$machine" = x86-64 ]; then dir=$x86 run=(); fi
        mkdir -p "$out/$machine/lens" "$out/$machine/bent_lens_dense"
        "${run[@]}" "$dir/tools/contour/contour" model --polylines "$out/lens.csv" --out "$out/$machine/lens/mesh.obj" \
            --normals-out "$out/$machine/lens/normals.csv" >"$out/$machine/lens/summary.txt" 2>/dev/null
        "${run[@]}" "$dir/tools/model_probe/model_probe" "$out/lens.csv" "$out/$machine/lens"
        "${run[@]}" "$dir/tools/model_probe/model_probe" "$out/bent_lens.csv" "$out/$machine/bent_lens_dense" --solver dense
    done
    for case in lens bent_lens_dense; do
        python3 "$root/tools/arm64_compare.py" "$out/x86-64/$case" "$out/arm64/$case" || failed=1
    done
    [ "$failed" -eq 0 ] || fail "the arm64 models differ from the x86-64 ones beyond the tolerances (docs/ARM.md)"
}

case "$mode" in
sysroot)
    install_host_tools
    make_sysroot
    ;;
all)
    install_host_tools
    make_sysroot
    configure
    build_targets
    run_tests "$ALL_PREFIXES" "$PIPELINE_OTHER_BODIES"
    compare_with_x86
    ;;
ci)
    install_host_tools
    make_sysroot
    configure
    # shellcheck disable=SC2086  # one word per target
    build_targets $CI_TARGETS
    run_tests "$CI_PREFIXES" "$CI_EXCLUDED"
    ;;
*)
    sed -n '2,9p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
    exit 2
    ;;
esac
