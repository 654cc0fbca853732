#!/usr/bin/env bash
# The main job on a bundled default: installs, builds (Release) and gets the meshes, then
#   1. makes a noisy test cloud: fandisk (a CAD test mesh, never trained on), 20,000 points,
#      1 % noise, with its ground truth;
#   2. filters it with the shipped models (models/default): classify, perturb, normals,
#      position update, kappa = 6 -> build/demo/fandisk_dfnf.ply;
#   3. prints a table against the PCA, jet and bilateral baselines run in the same process
#      (MSAE, RMSE, Chamfer, seconds);
#   4. draws pictures: the filtered clouds side by side, the normal error as a heat map and the
#      classifier's feature points.
# Everything lands in build/demo/.
#   scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=OFF
out=build/demo
mkdir -p "$out"
echo "fandisk" > "$out/split.txt"
# Upright (not randomly rotated, unlike the training data), so that the pictures show the usual view.
[ -f "$out/dataset/manifest.tsv" ] ||
  ./build/train/dfnf-dataset --config configs/dataset.yaml --split "$out/split.txt" --output "$out/dataset" \
    --levels 0.01 --no-rotate >/dev/null
noisy="$out/dataset/fandisk/noise_0.01.ply"

./build/infer/dfnf-infer --model models/default --input "$noisy" --output "$out/fandisk_dfnf.ply"
echo
./build/infer/dfnf-compare --dataset "$out/dataset" --model models/default --mesh fandisk --levels 0.01 \
  --normals pca,jet,bf --filters jet-smooth,bilateral,pca+update --tables summary \
  --title "dfnf against classical baselines" --save-clouds "$out/clouds" \
  -o "$out/table.md" --jsonl "$out/scores.jsonl" 2>/dev/null

render=(./build/infer/dfnf-render --dataset "$out/dataset" --mesh fandisk --level 0.01)
c="$out/clouds/fandisk_0.01"
"${render[@]}" -o "$out/filtered.png" \
  -i "$noisy" -t "noisy input" -i "${c}_pca-update_filter.ply" -t "PCA+update" \
  -i "${c}_bilateral_filter.ply" -t "bilateral" -i "$out/fandisk_dfnf.ply" -t "dfnf" \
  -i "$out/dataset/fandisk/clean.ply" -t "ground truth" >/dev/null
"${render[@]}" --color error -o "$out/normal_error.png" \
  -i "${c}_pca_normals.ply" -t "PCA" -i "${c}_jet_normals.ply" -t "jet" -i "${c}_bf_normals.ply" -t "BF" \
  -i "${c}_dfnf_normals.ply" -t "dfnf" >/dev/null
"${render[@]}" --color features -o "$out/features.png" -i "${c}_dfnf_normals.ply" -t "dfnf feature points" >/dev/null
for kind in classifier feature nonfeature; do cp "models/default/$kind/loss.png" "$out/loss_$kind.png"; done
echo
echo "Results in $out/:"
echo "  fandisk_dfnf.ply   the filtered cloud (position, normal, quality, label per input point, in input order)"
echo "  filtered.png       noisy input, PCA+update, bilateral, dfnf and the ground truth, side by side"
echo "  normal_error.png   angle to the ground-truth normal per point, PCA, jet, BF and dfnf"
echo "  features.png       the classifier's feature points in red"
echo "  loss_*.png         training curves of the shipped models"
echo "  table.md           the table above"
