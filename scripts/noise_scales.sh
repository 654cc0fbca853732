#!/usr/bin/env bash
# The two scales of the noise estimate (libdfnf/geometry/surface_noise.h): σ̂ ÷ r_avg from
# quadric fits over k = 8 and k = 20 neighbours on every noisy cloud of the seed-7 training sets
# (build/tuning/{cad,poly,smooth} and their -scan4 virtual scans, all four noise levels, made by
# scripts/score_training_meshes.sh), then the line fine_ratio − fine_slope·x (x = σ̂_20 ÷ r_avg)
# under nine in ten of the ratios σ̂_8 ÷ σ̂_20, by least absolute deviation at the 10 % quantile.
# With CLOUDS, also the two scales of those clouds (real scans, say) and what the line makes of
# them.
#   scripts/noise_scales.sh [CLOUDS...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DFNF_BUILD_DIR:-build}
tool=$bin/analysis/noise_estimate
[ -x "$tool" ] || { echo "$tool missing: build with -DDFNF_BUILD_LEARNING=ON (scripts/build.sh)" >&2; exit 1; }
clouds=$(ls build/tuning/{cad,poly,smooth}{,-scan4}/*/noise_*.ply 2>/dev/null | paste -sd, -)
[ -n "$clouds" ] || { echo "no training clouds: run scripts/score_training_meshes.sh cad|poly|smooth first" >&2; exit 1; }
table=$(mktemp)
trap 'rm -f "$table"' EXIT
"$tool" --k 8,20 --clouds "$clouds" > "$table"
extra=""
[ $# -gt 0 ] && extra=$("$tool" --k 8,20 --clouds "$(printf '%s,' "$@" | sed 's/,$//')")
python3 - "$table" "$extra" <<'PY'
import sys
rows = [l.split("|") for l in open(sys.argv[1]) if l.startswith("| build")]
x = [float(r[5]) for r in rows]
ratio = [float(r[4]) / float(r[5]) for r in rows]
def loss(a, b, tau=0.1):
    return sum(max(tau * e, (tau - 1) * e) for e in (r - (a - b * v) for v, r in zip(x, ratio)))
best = min(((loss(a / 1000, b / 1000), a / 1000, b / 1000) for a in range(850, 1001) for b in range(0, 301, 2)))
_, a, b = best
below = sum(r < a - b * v for v, r in zip(x, ratio))
print(f"{len(rows)} training clouds; the 10 % line: fine_ratio {a:.3f}, fine_slope {b:.3f} ({below} below it)")
print("| cloud | σ̂_8 ÷ r_avg | σ̂_20 ÷ r_avg | ratio | line | noise ÷ σ̂_20 |")
print("|---|---|---|---|---|---|")
def show(line):
    r = line.split("|")
    fine, coarse = float(r[4]), float(r[5])
    expected = max(0.5, a - b * coarse)
    kept = min(1.0, fine / expected / coarse) if coarse > 0 else 1.0
    print(f"| {r[1].strip()} | {fine:.3f} | {coarse:.3f} | {fine / coarse if coarse else 0:.3f} | {expected:.3f} | {kept:.3f} |")
for line in open(sys.argv[1]):
    if line.startswith("| build") and float(line.split("|")[4]) / float(line.split("|")[5]) < a - b * float(line.split("|")[5]):
        show(line)
for line in sys.argv[2].splitlines():
    if line.startswith("| ") and not line.startswith("| cloud") and not line.startswith("|---"):
        show(line)
PY
