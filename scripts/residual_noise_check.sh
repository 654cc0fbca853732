#!/usr/bin/env bash
# How the networks do on the nearly clean points that the filter's later passes give them,
# on the procedural shapes no network has seen (build/tuning/heldout-cad, or with
# DFNF_SET=heldout-smooth the smooth ones; made by scripts/score_training_meshes.sh SET).
# For each model folder, the mean surface-GT MSAE of
#   refit: normals re-estimated (--normals-only) at the points that REFERENCE's filter left, and
#   T:     normals of the 1 % clouds moved toward their clean samples, clean + T (noisy - clean).
#   scripts/residual_noise_check.sh REFERENCE_MODEL_DIR MODEL_DIR... [-- T...]   (T default 0.2 0.5)
# Writes build/tuning/residual_noise/SET/. Binaries: $DFNF_BUILD_DIR (default build/).
set -euo pipefail
cd "$(dirname "$0")/.."
reference=${1:?usage: scripts/residual_noise_check.sh REFERENCE_MODEL_DIR MODEL_DIR... [-- T...]}
shift
models=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do models+=("$1"); shift; done
[ $# -gt 0 ] && shift
scales=("$@")
[ ${#scales[@]} -gt 0 ] || scales=(0.2 0.5)
bin=${DFNF_BUILD_DIR:-build}
set_name=${DFNF_SET:-heldout-cad}
case "$set_name" in
  heldout-cad) meshes=$(printf "cad7-%04d " 0 1 2 3 4 5 6 7) ;;
  heldout-smooth) meshes=$(printf "smooth7-%04d " 0 1 2 3 4) ;;
  *) echo "DFNF_SET=$set_name: use heldout-cad or heldout-smooth" >&2; exit 2 ;;
esac
count=$(wc -w <<<"$meshes")
data=build/tuning/$set_name
[ -f $data/manifest.tsv ] || { echo "$data missing: run scripts/score_training_meshes.sh $set_name first" >&2; exit 1; }
out=build/tuning/residual_noise/$set_name
mkdir -p $out
msae() {  # msae INPUT MODEL TAG MESH: normals-only on INPUT, scored against MESH; prints the MSAE
  "$bin/infer/dfnf-infer" --input "$1" --output "$out/$3.ply" --normals-only -m "$2" >/dev/null 2>&1
  "$bin/infer/dfnf-eval" --dataset $data --mesh "$4" --level 0.01 --result "$out/$3.ply" --json "$out/$3.json" >/dev/null
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['normals_surface_gt']['msae'])" "$out/$3.json"
}
mean_msae() {  # mean_msae SUFFIX: $model's mean MSAE over the clouds $out/MESH_SUFFIX.ply
  local sum=0
  for mesh in $meshes; do sum=$(echo "$sum + $(msae $out/${mesh}_$1.ply "$model" ${tag}_${mesh}_$1 $mesh)" | bc -l); done
  printf ' %8.4f' "$(echo "$sum / $count" | bc -l)"
}
# The clouds: REFERENCE's filtered points, and the blends.
for mesh in $meshes; do
  "$bin/infer/dfnf-infer" --input $data/$mesh/noise_0.01.ply --output $out/${mesh}_filtered.ply -m "$reference" >/dev/null 2>&1
  for t in "${scales[@]}"; do
    python3 - $data/$mesh/clean.ply $data/$mesh/noise_0.01.ply $out/${mesh}_t$t.ply "$t" <<'PY'
import struct, sys
clean_path, noisy_path, out_path, t = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
def split(path):  # header, body, record size (both files: x y z as the first three doubles)
    data = open(path, 'rb').read()
    end = data.index(b'end_header\n') + len(b'end_header\n')
    head = data[:end].decode()
    n = int(head.split('element vertex ')[1].split()[0])
    return data[:end], data[end:], (len(data) - end) // n, n
_, cb, cr, n = split(clean_path)
nh, nb, nr, m = split(noisy_path)
assert n == m, f"{clean_path}: {n} clean samples for {m} noisy points"
out = bytearray(nb)
for i in range(n):
    c = struct.unpack_from('<3d', cb, i * cr)
    p = struct.unpack_from('<3d', nb, i * nr)
    struct.pack_into('<3d', out, i * nr, *(c[k] + t * (p[k] - c[k]) for k in range(3)))
open(out_path, 'wb').write(nh + bytes(out))
PY
  done
done
printf '%-28s %8s' model refit; for t in "${scales[@]}"; do printf ' %8s' "T=$t"; done; echo
for model in "${models[@]}"; do
  tag=$(basename "$model")
  printf '%-28s' "$model"
  mean_msae filtered
  for t in "${scales[@]}"; do mean_msae "t$t"; done
  echo
done
