#!/usr/bin/env bash
# The feature net's diagnosis: one change at a time against the CPU default, each trained for
# EPOCHS epochs (10) on the dataset of scripts/train_default.sh and validated on the same
# held-out meshes (dragknob, cow, cad1-0000..0009). Writes build/diagnosis/VARIANT/feature/
# (metrics.csv, loss.png) and prints a Markdown table of the validation curves.
#   scripts/learning_diagnosis.sh [EPOCHS] > docs/tuning/learning_diagnosis.md
# (binaries from $DFNF_BUILD_DIR, default build/; DFNF_DIAGNOSIS_VARIANTS picks variants)
# Variants:
#   pair          the default: unordered pair + membership (loss.feature_target: pair)
#   widest        pair, on labels whose pair is the widest of the patch (ground_truth.pair_rule:
#                 widest, the paper's reading; the dataset is built into build/datasets/train-widest)
#   ordered       the paper's ordered (dominant, secondary) target
#   signed        pair, but each normal compared with its z >= 0 label sign, not up to sign
#   real-only     pair, trained on the train split's real meshes only (no procedural shapes)
#   width32       pair, twice the network width
#   lr3e-4        pair, a third of the learning rate
set -euo pipefail
cd "$(dirname "$0")/.."
epochs=${1:-10}
bin=${DFNF_BUILD_DIR:-build}
[ -f build/datasets/train/manifest.tsv ] || { echo "learning_diagnosis.sh: build the dataset first (scripts/train_default.sh)" >&2; exit 1; }
out=build/diagnosis
mkdir -p "$out"
variant_override() {
  case "$1" in
    pair) echo "" ;;
    widest) echo "feature: {loss: {feature_target: pair}, data: {manifest: build/datasets/train-widest/manifest.tsv}}" ;;
    ordered) echo "feature: {loss: {feature_target: ordered}}" ;;
    signed) echo "feature: {loss: {feature_target: pair, sign_invariant: false}}" ;;
    real-only) echo "feature: {loss: {feature_target: pair}, data: {exclude_prefix: cad}}" ;;
    width32) echo "feature: {loss: {feature_target: pair}, model: {width: 32}}" ;;
    lr3e-4) echo "feature: {loss: {feature_target: pair}, optimizer: {lr: 0.0003}}" ;;
  esac
}
variants=${DFNF_DIAGNOSIS_VARIANTS:-"pair widest ordered signed real-only width32 lr3e-4"}
if [[ " $variants " == *" widest "* ]] && [ ! -f build/datasets/train-widest/manifest.tsv ]; then
  sed -e 's#^  pair_rule: .*#  pair_rule: widest#' -e 's#^  output: .*#  output: build/datasets/train-widest#' \
    configs/dataset.yaml > "$out/dataset-widest.yaml"
  "$bin/train/dfnf-dataset" --config "$out/dataset-widest.yaml" --levels 0.005,0.01,0.015,0.02 --procedural 300 >&2
fi
for v in $variants; do
  [ -f "$out/$v/feature/metrics.csv" ] && [ "$(($(wc -l < "$out/$v/feature/metrics.csv") - 1))" -ge "$epochs" ] && continue
  override=$(variant_override "$v")
  config=$out/$v.yaml
  if [ -n "$override" ]; then
    # The default's own feature section is replaced by the variant's.
    awk '/^feature:/ {skip = 1; next} skip && /^[^ #]/ {skip = 0} !skip' configs/cpu.yaml > "$config"
    echo "$override" >> "$config"
  else
    cp configs/cpu.yaml "$config"
  fi
  resume=()
  [ -d "$out/$v/feature" ] && resume=(--resume)
  "$bin/train/dfnf-train" --config "$config" --models feature --epochs "$epochs" -o "$out/$v" "${resume[@]}" >&2
done
echo "# The feature net's diagnosis"
echo
echo "Made by \`DFNF_DIAGNOSIS_VARIANTS=\"$variants\" scripts/learning_diagnosis.sh $epochs\`: each variant changes one thing of configs/cpu.yaml's"
echo "feature net and trains it for $epochs epochs of 36,000 patches; validation on dragknob, cow and"
echo "the procedural shapes cad1-0000 to cad1-0009 (the pair RMS over all of them: \`build/analysis/validation_breakdown\`"
echo "splits it by mesh and noise level)."
echo
echo "| variant | train loss, epoch 1 → $epochs | pair RMS angle, epoch 1 → best (deg) | membership | sharp normal (deg) | PCA normal (deg) |"
echo "|---|---|---|---|---|---|"
for v in $variants; do
  awk -F, -v v="$v" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    NR == 2 { first_loss = $col["train_loss"]; first_pair = $col["pair_rms_angle_deg"] }
    { last_loss = $col["train_loss"]; if (best == "" || $col["pair_rms_angle_deg"] < best) { best = $col["pair_rms_angle_deg"];
      member = $col["membership_accuracy"]; sharp = $col["surface_rms_angle_deg"]; pca = $col["pca_rms_angle_deg"] } }
    END { printf "| %s | %.3f → %.3f | %.1f → %.1f | %s | %s | %.1f |\n", v, first_loss, last_loss, first_pair, best,
          (member > 0 ? sprintf("%.3f", member) : "—"), (sharp > 0 ? sprintf("%.1f", sharp) : "—"), pca }' "$out/$v/feature/metrics.csv"
done
echo
echo "For \`ordered\` the last column is the patch's PCA normal against the dominant normal alone."
echo "What the figures say is in docs/learning.md (\"Targets that are well posed\")."
echo
echo "Validation pair RMS angle (deg) per epoch:"
echo
printf "| epoch |"; for v in $variants; do printf " %s |" "$v"; done; echo
printf "|---|"; for v in $variants; do printf "%s" "---|"; done; echo
for e in $(seq 1 "$epochs"); do
  printf "| %d |" "$e"
  for v in $variants; do
    awk -F, -v e="$e" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $1 == e { printf " %.2f |", $col["pair_rms_angle_deg"] }' \
      "$out/$v/feature/metrics.csv"
  done
  echo
done
