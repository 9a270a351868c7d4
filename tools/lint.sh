#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over the core and the C ABI, using build/compile_commands.json.
#   bash tools/lint.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
[ -f "$build/compile_commands.json" ] || { echo "lint: configure $build first (bash tools/bootstrap.sh test)" >&2; exit 2; }
cd "$root"
find libcontour/src capi/src -name '*.cpp' -print0 | xargs -0 -n 4 -P "$(nproc)" clang-tidy -p "$build" --quiet --warnings-as-errors="*"
