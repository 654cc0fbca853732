#!/usr/bin/env bash
# The noise-adaptive filtering's two knobs (inference.max_shift, inference.stop_shift) on the
# seed-7 training clouds of scripts/score_training_meshes.sh (never the test split), against
# κ = 6 fixed passes. Prints a Markdown table: per set and setting, the mean surface-GT MSAE
# single shot / after filtering and the RMSE (x1e-3).
#   scripts/tune_adaptive.sh [MODEL_DIR] [SET ...]        (default: models/default, cad smooth)
# env DFNF_ADAPTIVE_GRID: "MAX:STOP ..." (default "3:0.1 2:0.1 4:0.1 3:0.05 3:0.2"); "fixed" = κ = 6.
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
shift || true
sets=("$@")
[ ${#sets[@]} -gt 0 ] || sets=(cad smooth)
grid=${DFNF_ADAPTIVE_GRID:-"fixed 3:0.1 2:0.1 4:0.1 3:0.05 3:0.2"}
configs=build/tuning/adaptive
mkdir -p "$configs"
echo "| set | max_shift : stop_shift | MSAE single | MSAE after filtering | RMSE (×1e-3) |"
echo "|---|---|---|---|---|"
for set in "${sets[@]}"; do
  for g in $grid; do
    if [ "$g" = fixed ]; then
      flags=(--iterations 6)
    else
      config=$configs/${g/:/_}.yaml
      sed -e "s#^  max_shift: [^ ]*#  max_shift: ${g%%:*}#" -e "s#^  stop_shift: [^ ]*#  stop_shift: ${g##*:}#" \
        configs/infer.yaml > "$config"
      flags=(--config "$config")
    fi
    mean=$(bash scripts/score_training_meshes.sh "$set" --model "$model" "${flags[@]}" | grep '^mean')
    echo "$mean" | awk -v s="$set" -v g="$g" '{ printf "| %s | %s | %s | %s | %s |\n", s, g, $3, $5, $7 }'
  done
done
