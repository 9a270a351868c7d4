#!/usr/bin/env bash
# The main job on the bundled demo data: runs every stage of the field
# pipeline that exists so far, and says plainly which stages do not exist yet.
#   run_demo.sh CONTOUR_BINARY OUTPUT_DIR
set -euo pipefail
contour=$1
out=$2
mkdir -p "$out"

echo "== $("$contour" version)"
echo "== stages run: none of the field pipeline yet."
echo "   not yet implemented: vectorize (issue 5), georef (issue 6), normals (issue 3), model (issue 4)."
echo "   the library, its error model and the C ABI's version calls are built and tested (bash tools/bootstrap.sh test)."
