#!/bin/bash
# Refreshes capi/abi/libcontour.so.N.abi from a GCC build of the library
# (default build/). Do it when a release publishes new ct_* functions or
# fields; an incompatible change needs CT_ABI_VERSION bumped first.
#   bash tools/update_abi_baseline.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
abi="$(sed -n 's/^#define CT_ABI_VERSION \([0-9]*\)$/\1/p' "$root/capi/include/contour.h")"
cmake --build "$build" --target contour_capi
cmake -DLIBRARY="$build/capi/libcontour.so" -DHEADERS="$root/capi/include" \
      -DOUT="$root/capi/abi/libcontour.so.$abi.abi" -P "$root/capi/abi/abidw.cmake"
echo "wrote capi/abi/libcontour.so.$abi.abi"
