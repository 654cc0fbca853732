#!/usr/bin/env bash
# The study behind the CPU default (docs/training.md, "Choosing the CPU default"): trains the feature
# net in several network forms for the same wall-clock budget on the training split and
# reports training samples/s (the trainer's, loader included), inference maps/s (synthetic,
# build/bench/network_throughput) and the validation RMS angle reached.
#
#   scripts/network_study.sh [MINUTES_PER_VARIANT (default 4)] [VARIANTS...]
#   VARIANTS are stem:width:input_size, default: cifar:64:48 cifar:16:32 imagenet:32:48 imagenet:16:48 imagenet:32:32
# Needs the training dataset: build/train/dfnf-dataset --config configs/dataset.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-4}
shift || true
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(cifar:64:48 cifar:16:32 imagenet:32:48 imagenet:16:48 imagenet:32:32)
out=build/study
mkdir -p "$out"
[ -f build/datasets/train/manifest.tsv ] || build/train/dfnf-dataset --config configs/dataset.yaml
printf "%-16s %14s %14s %16s %8s\n" variant "train samp/s" "infer maps/s" "val RMS angle" epochs | tee "$out/summary.txt"
for v in "${variants[@]}"; do
  IFS=: read -r stem width size <<<"$v"
  cfg="$out/$stem-$width-$size.yaml"
  cat > "$cfg" <<YAML
models: [feature]
model: {stem: $stem, width: $width, input_size: $size}
data: {manifest: build/datasets/train/manifest.tsv, patches_per_mesh: 100, validation_patches_per_mesh: 200}
run: {output: $out/$stem-$width-$size, epochs: 1000, batch_size: 64, seed: 1, threads: 2, max_minutes: $minutes}
YAML
  rm -rf "$out/$stem-$width-$size"
  build/train/dfnf-train -c "$cfg" > "$out/$stem-$width-$size.log" 2>&1
  csv="$out/$stem-$width-$size/feature/metrics.csv"
  infer=$(build/bench/network_throughput --seconds 2 --variants "$v" | awk '/feature/ {print $(NF-1)}')
  awk -F, -v v="$v" -v infer="$infer" 'NR > 1 { n++; s += $8; a = $7 } END { printf "%-16s %14.0f %14s %13.2f deg %8d\n", v, s / n, infer, a, n }' "$csv" | tee -a "$out/summary.txt"
done
