#!/usr/bin/env bash
# The shipped classifier's and feature net's validation figures per held-out mesh and noise
# level (build/analysis/validation_breakdown), as Markdown:
#   scripts/validation_breakdown.sh [MODEL_DIR] > docs/tuning/validation_breakdown.md
# Needs the dataset of scripts/train_default.sh and a build with benchmarks (scripts/build.sh;
# env DFNF_BUILD_DIR: that build, default build).
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/default}
bin=${DFNF_BUILD_DIR:-build}/analysis/validation_breakdown
[ -x "$bin" ] || { echo "validation_breakdown.sh: $bin missing: run scripts/build.sh" >&2; exit 1; }
echo "# Validation per mesh and noise level"
echo
echo "Made by \`scripts/validation_breakdown.sh $model\`: the validation patches of each held-out"
echo "mesh at each of its noise levels (500 each), scored as the trainer scores them."
echo
echo "## Classifier"
echo
"$bin" --model "$model/classifier/best.pt" 2>/dev/null | grep -v "^\[20"
echo
echo "The last two rows are a draw of their own, 500 patches per mesh (as the trainer validates),"
echo "with the threshold chosen on them as the trainer chooses it: the highest recall at a"
echo "precision of at least 0.85; *CAD-like* leaves out cow and the smooth shapes."
echo
echo "## Feature net"
echo
echo "Angles are RMS over the patches, in degrees. *pair*: both normals after the best matching;"
echo "*sharp*: the likelier face against the point's own; *PCA*: the patch's PCA normal against"
echo "the point's own face; *membership*: the likelier face is the point's own; *ceiling*: the"
echo "membership when each face's plane is fitted to the noisy neighbours truly on it and p goes"
echo "to the nearer half-plane; *oracle-fit pair*: those two fitted planes against the pair."
echo
"$bin" --model "$model/feature/best.pt" 2>/dev/null | grep -v "^\[20"
