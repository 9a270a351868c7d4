#!/usr/bin/env bash
# The main job on the bundled demo data (docs/DEMO.md): photographed logging
# sketches of the drifts through a synthetic folded vein, then the field
# pipeline on the photos: vectorize, georeference, normals with the suggested
# pins answered, RBF model, mesh files and a picture, and a summary.
#   run_demo.sh BUILD_DIR OUTPUT_DIR
set -euo pipefail
build=$1
out=$2
demo="$build/tools/demo/contour_demo"
mkdir -p "$out"
# Photos of an earlier run would mix with these: start the folder afresh.
rm -rf "$out/photos"

echo "== $("$build/tools/contour/contour" version)"
echo "== field input: sketch photos (JPEG) + SKETCH.json of every mapped rib, back and face of the drifts"
echo "   through a synthetic folded vein at E 520000 N 6700000 (tools/synth; deterministic seed)"
"$demo" photos --out "$out/photos" --body folded_vein
echo "== field pipeline on the photos: vectorize -> georef -> normals + pins -> model -> mesh -> picture"
"$demo" run --photos "$out/photos" --out "$out" --truth folded_vein
echo "== the model's picture: $out/orebody.png (plan view left, oblique from the south-east right)"
