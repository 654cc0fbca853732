#!/usr/bin/env bash
# dfnf on raw point sets without ground truth (libcgal-demo's data/points_3): filters each
# scan with models/default and the default settings and draws before/after pictures, both shaded by PCA
# normals (k = 20) so that the noise shows the same way in each, plus dfnf's feature points.
# Writes build/scans/NAME_dfnf.ply and build/scans/NAME.png (binaries: $DFNF_BUILD_DIR, default build/).
#   scripts/real_scans.sh [NAME.xyz|NAME.ply ...]   (default: kitten.xyz oni.ply hippo1.ply building.ply)
set -euo pipefail
cd "$(dirname "$0")/.."
points=${DFNF_CACHE:-$HOME/.cache/dfnf}/data/points_3
[ -d "$points" ] || bash datasets/get_meshes.sh >/dev/null
scans=("$@")
[ ${#scans[@]} -gt 0 ] || scans=(kitten.xyz oni.ply hippo1.ply building.ply)
out=build/scans
bin=${DFNF_BUILD_DIR:-build}
mkdir -p "$out"
for scan in "${scans[@]}"; do
  name=${scan%.*}
  start=$(date +%s.%N)
  count=$("$bin"/infer/dfnf-infer --model models/default --input "$points/$scan" --output "$out/${name}_dfnf.ply" 2>&1 |
    sed -n 's/.*: \([0-9]*\) points; models.*/\1/p')
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  "$bin"/infer/dfnf-render --pca-shading -o "$out/$name.png" \
    -i "$points/$scan" -t "$name: input" -i "$out/${name}_dfnf.ply" -t "dfnf" >/dev/null
  "$bin"/infer/dfnf-render --color features -o "$out/${name}_features.png" -i "$out/${name}_dfnf.ply" -t "$name: dfnf feature points" >/dev/null
  printf '%-14s %8s points  %6.1f s  -> %s/%s.png\n' "$name" "$count" "$seconds" "$out" "$name"
done
