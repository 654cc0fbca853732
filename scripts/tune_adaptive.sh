#!/usr/bin/env bash
# The noise-adaptive filtering's two knobs (inference.max_shift, inference.stop_shift) on the
# seed-7 training clouds of scripts/score_training_meshes.sh (never the test split), against
# κ = 6 fixed passes, at several noise levels. Prints a Markdown table: per set, noise level and
# setting, the mean surface-GT MSAE single shot / after filtering and the RMSE (x1e-3).
#   scripts/tune_adaptive.sh [MODEL_DIR] [SET ...]        (default: models/default, cad smooth)
# env DFNF_ADAPTIVE_GRID: "MAX:STOP ..." (default "fixed 3:0.4 6:0.4 100:0.4 100:0.1");
#     "fixed" = κ = 6 passes, not adaptive.
# env DFNF_NOISE_LEVELS: the levels, fractions of the diagonal (default "0.005 0.01 0.02").
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
shift || true
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(cad smooth)
grid=${DFNF_ADAPTIVE_GRID:-"fixed 3:0.4 6:0.4 100:0.4 100:0.1"}
levels=${DFNF_NOISE_LEVELS:-"0.005 0.01 0.02"}
configs=build/tuning/adaptive
mkdir -p "$configs"
echo "| set | noise | max_shift : stop_shift | MSAE single | MSAE after filtering | RMSE (×1e-3) |"
echo "|---|---|---|---|---|---|"
for set in "${sets[@]}"; do
  for level in $levels; do
  for g in $grid; do
    if [ "$g" = fixed ]; then
      flags=(--iterations 6)
    else
      config=$configs/${g/:/_}.yaml
      sed -e "s#^  max_shift: [^ ]*#  max_shift: ${g%%:*}#" -e "s#^  stop_shift: [^ ]*#  stop_shift: ${g##*:}#" \
        configs/infer.yaml > "$config"
      flags=(--config "$config")
    fi
    mean=$(DFNF_NOISE=$level bash scripts/score_training_meshes.sh "$set" --model "$model" "${flags[@]}" | grep '^mean')
    echo "$mean" | awk -v s="$set" -v n="$level" -v g="$g" '{ printf "| %s | %s | %s | %s | %s | %s |\n", s, n, g, $3, $5, $7 }'
  done
  done
done
