#!/usr/bin/env bash
# The two scales of the noise estimate (libdfnf/geometry/surface_noise.h). On every noisy cloud
# of the seed-7 tuning sets that exist under build/tuning/ (made by
# scripts/score_training_meshes.sh, with DFNF_POINTS=5000 for the sparse ones), it measures σ̂
# from quadric fits over k = 8 and k = 20 neighbours, then fits the line
# fine_ratio − fine_slope·x (x = σ̂_20 ÷ r_avg) through the median of the ratios σ̂_8 ÷ σ̂_20 of
# the procedural smooth shapes (heldout-smooth, dense and sparse, all noise levels), by least
# absolute deviation. Then, per set and noise level, it prints what σ̂ ÷ σ reads at 20
# neighbours alone and with the two scales combined by that line (held within 0.5 and 1). With CLOUDS, also the two
# scales of those clouds (real scans, say) and what the line keeps of σ̂_20.
#   scripts/noise_scales.sh [CLOUDS...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${DFNF_BUILD_DIR:-build}
tool=$bin/analysis/noise_estimate
[ -x "$tool" ] || { echo "$tool missing: build with -DDFNF_BUILD_LEARNING=ON (scripts/build.sh)" >&2; exit 1; }
for need in heldout-smooth heldout-smooth-pts5000; do
  [ -f build/tuning/$need/manifest.tsv ] || {
    echo "build/tuning/$need missing: run [DFNF_POINTS=5000] scripts/score_training_meshes.sh heldout-smooth first" >&2
    exit 1
  }
done
table=$(mktemp)
trap 'rm -f "$table"' EXIT
for set in cad poly smooth heldout-cad heldout-smooth cad-pts5000 poly-pts2000 smooth-pts5000 \
           heldout-cad-pts5000 heldout-smooth-pts5000; do
  [ -f build/tuning/$set/manifest.tsv ] || continue
  echo "set $set" >> "$table"
  "$tool" --manifest build/tuning/$set/manifest.tsv --scales 8,20 >> "$table"
done
extra=""
[ $# -gt 0 ] && extra=$("$tool" --k 8,20 --clouds "$(printf '%s,' "$@" | sed 's/,$//')")
python3 - "$table" "$extra" <<'PY'
import os, sys
rows, current = [], None
for line in open(sys.argv[1]):
    if line.startswith("set "):
        current = line.split()[1]
        continue
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) != 6 or not cells[1][:1].isdigit():
        continue
    level, spread, fine, coarse = float(cells[1]), float(cells[2]), float(cells[3]), float(cells[4])
    rows.append((current, cells[0], level, coarse * spread, fine, coarse))  # x = σ̂_20 ÷ r_avg; ratios to σ
smooth = [(x, fine / coarse) for s, _, _, x, fine, coarse in rows if s.startswith("heldout-smooth")]
def deviation(a, b):
    return sum(abs(r - (a - b * x)) for x, r in smooth)
_, a, b = min((deviation(a / 1000, b / 1000), a / 1000, b / 1000) for a in range(850, 1301, 5) for b in range(0, 401, 5))
def combined(fine, coarse, x):
    return min(coarse, fine / min(1.0, max(0.5, a - b * x)))
print(f"median line over {len(smooth)} procedural smooth clouds: fine_ratio {a:.3f}, fine_slope {b:.3f}")
print("| set | level | clouds | σ̂_20 ÷ σ | σ̂ ÷ σ, two scales |")
print("|---|---|---|---|---|")
for s in dict.fromkeys(r[0] for r in rows):
    for level in sorted({r[2] for r in rows if r[0] == s}):
        group = [r for r in rows if r[0] == s and r[2] == level and r[1] != "cheese"]
        alone = [r[5] for r in group]
        both = [combined(r[4], r[5], r[3]) for r in group]
        print(f"| {s} | {level:g} | {len(group)} | {min(alone):.3f}–{max(alone):.3f} | {min(both):.3f}–{max(both):.3f} |")
cheese = sorted((r for r in rows if r[1] == "cheese"), key=lambda r: (r[0], r[2]))
if cheese:
    print("cheese (left out above):", ", ".join(f"{r[0]} {r[2]:g}: {r[5]:.2f} → {combined(r[4], r[5], r[3]):.2f}" for r in cheese))
scans = [l for l in sys.argv[2].splitlines() if l.startswith("| ") and not l.startswith("| cloud")]
if scans:
    print("| cloud | σ̂_8 ÷ r_avg | σ̂_20 ÷ r_avg | ratio | line | noise ÷ σ̂_20 |")
    print("|---|---|---|---|---|---|")
    for line in scans:
        r = line.split("|")
        fine, coarse = float(r[4]), float(r[5])
        expected = min(1.0, max(0.5, a - b * coarse))
        kept = min(1.0, fine / expected / coarse) if coarse > 0 else 1.0
        print(f"| {os.path.basename(r[1].strip())} | {fine:.3f} | {coarse:.3f} | {fine / coarse if coarse else 0:.3f} | {expected:.3f} | {kept:.3f} |")
PY
