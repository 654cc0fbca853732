#!/usr/bin/env bash
# Tunes the classical baselines on TRAINING meshes only, and writes the winners into
# configs/baselines.yaml and the whole grid into docs/tuning/baselines.md.
#
# The clouds are the ones scripts/score_training_meshes.sh scores dfnf on: seed 7 (not the
# training data's 1), 20,000 points, 1 % noise, the sets cad (anchor cheese oblong mpi) and
# smooth (bunny00 armadillo bear cow dino homer knot1). No test mesh (datasets/splits/test.txt)
# is ever read. Each method is scored at each point of its own grid with
# `dfnf-compare --no-dfnf --no-oracle`; run g gives every method its g-th grid point at once,
# so the clouds are loaded and scored once per run, not once per method.
#
# The score is the mean over the two sets of each set's mean: RMSE ×1e-3 to the mesh for the
# filters, surface-GT MSAE (rad²) for the single-shot normal estimators. Each set counts half,
# so the seven smooth meshes do not outvote the four CAD-like ones. Ties keep the earlier point.
#
#   scripts/tune_baselines.sh [--dry-run]
#     DFNF_BUILD_DIR   the build folder with train/dfnf-dataset and infer/dfnf-compare (build)
#     DFNF_THREADS     threads per run (0 = all cores; default 1)
#     DFNF_POINTS=N    a profile for sparse clouds: the same meshes with N area samples each (the
#                      clouds of `DFNF_POINTS=N scripts/score_training_meshes.sh`, build/tuning/
#                      SET-ptsN), scored at 0.5 % and 1 % noise, the levels of bench/scan_benchmark.
#                      Only the filters are tuned, on a grid of smaller neighbourhoods that starts
#                      at configs/baselines.yaml's choice; the winners go to
#                      configs/baselines-ptsN.yaml and the grid to docs/tuning/baselines-ptsN.md.
# --dry-run prints the runs without running them; --collect tabulates the runs that finished
# (an interrupted grid) without starting others. Alone on 2 cores with DFNF_THREADS=2 the nine
# runs take 10 minutes, the first (every method) 3.5 of them.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${DFNF_BUILD_DIR:-build}
threads=${DFNF_THREADS:-1}
dry_run=${1:-}
for tool in train/dfnf-dataset infer/dfnf-compare; do
  [ -x "$build/$tool" ] || { echo "$build/$tool missing: build it (scripts/build.sh, or set DFNF_BUILD_DIR)" >&2; exit 1; }
done

declare -A set_meshes=([cad]="anchor cheese oblong mpi" [smooth]="bunny00 armadillo bear cow dino homer knot1")
points=${DFNF_POINTS:-}
[ -z "$points" ] || [[ "$points" =~ ^[1-9][0-9]*$ ]] || { echo "DFNF_POINTS=$points: give a positive count of points" >&2; exit 2; }
datasets=()
for set_name in cad smooth; do
  data=$build/tuning/$set_name
  if [ -n "$points" ]; then
    # The sparse clouds are score_training_meshes.sh's own: it draws them (all four levels, in
    # its order, so that the two scripts share one manifest).
    data=$data-pts$points
    if [ ! -f "$data/manifest.tsv" ] && [ -z "$dry_run" ]; then
      DFNF_BUILD_DIR=$build DFNF_POINTS=$points DFNF_DRAW_ONLY=1 scripts/score_training_meshes.sh "$set_name"
    fi
    datasets+=("$data")
    continue
  fi
  if [ ! -f "$data/manifest.tsv" ] && [ -z "$dry_run" ]; then
    mkdir -p "$data"
    tr ' ' '\n' <<<"${set_meshes[$set_name]}" > "$data.split.txt"
    # No test mesh, nor a mesh of the generalisation check, may enter.
    if grep -qxFf <(grep -hv -e '^#' -e '^$' datasets/splits/test.txt datasets/splits/unseen.txt) "$data.split.txt"; then
      echo "$data.split.txt: a tuning mesh is in datasets/splits/test.txt or unseen.txt" >&2; exit 1
    fi
    sed -e "s#^  split: .*#  split: $data.split.txt#" -e "s#^  output: .*#  output: $data#" -e 's#^  seed: .*#  seed: 7#' \
      configs/dataset.yaml > "$data.dataset.yaml"
    "$build/train/dfnf-dataset" --config "$data.dataset.yaml" --levels 0.01 --threads "$threads" >/dev/null
  fi
  datasets+=("$data")
done

runs=$build/tuning/baselines${points:+-pts$points}
mkdir -p "$runs"
command_line="DFNF_BUILD_DIR=$build DFNF_THREADS=$threads${points:+ DFNF_POINTS=$points} scripts/tune_baselines.sh${dry_run:+ $dry_run}"
python3 - "$build" "$runs" "$threads" "$dry_run" "$command_line" "$points" "${datasets[@]}" <<'PY'
import hashlib, json, os, re, subprocess, sys, time

build, runs, threads, dry_run, command_line, points, *datasets = sys.argv[1:]
sets = {re.sub(r"-pts[0-9]+$", "", os.path.basename(d)): d for d in datasets}
levels = "0.005,0.01" if points else "0.01"

# Each method's grid: YAML flow mappings for its section of configs/baselines.yaml. Their
# product is kept small: neighbourhood sizes around the defaults, iterations and rounds.
def product(**axes):
    points = [{}]
    for key, values in axes.items():
        points = [dict(p, **{key: v}) for p in points for v in values]
    return points

def flow(d):
    return "{" + ", ".join(f"{k}: {flow(v) if isinstance(v, dict) else v}" for k, v in d.items()) + "}"

weighted = {"k": 20, "iterations": 10, "normal_sigma": 0.35, "sheet_scale": 2, "min_sheet": 0.1}
bf_normals = {"radius": 5, "sigma_deg": 20, "iterations": 5, "initial": {"k": 100}}
# Each grid starts with the struct defaults, so that the first run is the untuned reference.
# VCM and BF normals keep their defaults, at which they trail PCA and jet on these clouds. The
# update-driven filters also vary the update's own σ_n and k, and WLOP its
# radius and iterations (explored first with dfnf-compare on the same clouds).
grids = {
    ("normals", "pca"): product(k=[100, 50, 150]),
    ("normals", "jet"): product(k=[100, 50, 150], degree=[2]),
    ("normals", "vcm"): [{"offset_radius": 5, "convolution_radius": 3}],
    ("normals", "bf"): [bf_normals],
    ("filters", "jet-smooth"): product(k=[100, 50, 150], degree=[2]),
    ("filters", "bilateral"): [dict(k=k, sharpness_deg=25, iterations=i, initial={"k": 100})
                               for k, i in [(60, 3), (30, 3), (60, 1), (100, 3)]],
    ("filters", "wlop"): [dict(radius=r, iterations=i) for r, i in [(4, 35), (3, 35), (3, 20), (3.5, 20), (3, 10)]],
    ("filters", "pca+update"): [dict(rounds=n, normals={"k": k}, update=dict(weighted, **u))
                                for n, k, u in [(6, 100, {}), (1, 100, {}), (2, 100, {}), (4, 100, {}), (2, 150, {}),
                                                (1, 100, {"normal_sigma": 0.5}), (1, 100, {"normal_sigma": 0.7}),
                                                (1, 100, {"k": 30, "normal_sigma": 0.5}), (2, 100, {"normal_sigma": 0.5})]],
    ("filters", "bf+update"): [dict(rounds=n, normals=bf_normals, update=dict(weighted, **u))
                               for n, u in [(6, {}), (2, {}), (1, {}), (2, {"normal_sigma": 0.5})]],
    ("filters", "pca+lu2018"): [dict(rounds=n, normals={"k": 100}, update={"k": k, "iterations": i})
                                for n, k, i in [(1, 20, 10), (2, 20, 10), (1, 10, 10), (4, 20, 10), (2, 10, 10)]],
}
if points:
    # Sparse clouds: the filters alone (bench/scan_benchmark runs no normal estimator), each grid
    # starting at configs/baselines.yaml's choice and going down in neighbourhood size, where a
    # surface's bend within the neighbourhood outweighs the noise it averages out.
    grids = {
        ("filters", "jet-smooth"): product(k=[50, 30, 20, 15, 10], degree=[2]),
        ("filters", "bilateral"): [dict(k=k, sharpness_deg=25, iterations=i, initial={"k": n})
                                   for k, i, n in [(30, 3, 100), (20, 3, 100), (15, 3, 50), (30, 1, 100), (20, 1, 50),
                                                   (20, 3, 50), (20, 1, 30), (15, 1, 30), (10, 1, 30), (20, 1, 20)]],
        ("filters", "pca+update"): [dict(rounds=r, normals={"k": n}, update=dict(weighted, normal_sigma=0.5, k=k))
                                    for r, n, k in [(1, 100, 20), (1, 50, 20), (1, 50, 14), (1, 50, 10), (1, 30, 10),
                                                    (1, 100, 14), (2, 50, 14), (1, 50, 7), (1, 30, 14), (1, 30, 7),
                                                    (1, 20, 10), (1, 20, 7), (1, 15, 7), (1, 10, 7), (1, 15, 5)]],
        ("filters", "pca+lu2018"): [dict(rounds=r, normals={"k": n}, update={"k": k, "iterations": 10})
                                    for r, n, k in [(1, 100, 10), (1, 50, 10), (1, 50, 7), (1, 30, 7), (2, 50, 7),
                                                    (1, 20, 7), (1, 30, 5), (1, 20, 5), (1, 15, 5), (1, 10, 5)]],
    }
size = max(len(g) for g in grids.values())
print(f"{sum(len(g) for g in grids.values())} grid points in {size} runs over {len(sets)} sets", file=sys.stderr)

results = {}  # (section, method, g) -> {"configuration": str, "scores": {set: [score per cloud]}}
started = time.time()
run_seconds = 0.0  # wall time of the finished runs, also of those an earlier call made
for g in range(size):
    chosen = {key: grid[g] for key, grid in grids.items() if g < len(grid)}
    yaml = ""
    for section in ("normals", "filters"):
        entries = "".join(f"  {m}: {flow(p)}\n" for (s, m), p in chosen.items() if s == section)
        yaml += f"{section}:\n{entries}" if entries else ""
    # Named by content, so that a finished run is reused (an interrupted grid resumes) and a
    # changed grid is run afresh.
    tag = hashlib.sha1(yaml.encode()).hexdigest()[:10]
    config = f"{runs}/{tag}.yaml"
    normals = ",".join(m for (s, m) in chosen if s == "normals")
    filters = ",".join(m for (s, m) in chosen if s == "filters")
    for set_name, data in sets.items():
        jsonl = f"{runs}/{tag}_{set_name}.jsonl"
        cmd = [f"{build}/infer/dfnf-compare", "-d", data, "--levels", levels, "--no-dfnf", "--no-oracle",
               "--baselines", config, "--normals", normals, "--filters", filters, "--tables", "timing",
               "-j", threads, "-o", f"{runs}/{tag}_{set_name}.md"]
        if dry_run == "--dry-run":
            print(" ".join(cmd), file=sys.stderr)
            continue
        with open(config, "w") as f:
            f.write(yaml)
        if not os.path.exists(jsonl) and dry_run == "--collect":
            continue
        if not os.path.exists(jsonl):
            start = time.time()
            # dfnf-compare writes only .jsonl names; the finished file is renamed into place.
            partial = jsonl[:-len(".jsonl")] + ".part.jsonl"
            subprocess.run(cmd + ["--jsonl", partial], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(jsonl + ".seconds", "w") as f:
                f.write(f"{time.time() - start:.1f}\n")
            os.rename(partial, jsonl)
        run_seconds += float(open(jsonl + ".seconds").read())
        for line in open(jsonl):
            cloud = json.loads(line)
            for m in cloud["methods"]:
                section = "normals" if m["protocol"] == "normals" else "filters"
                entry = results.setdefault((section, m["method"], g), {"configuration": m["configuration"], "scores": {}})
                score = m["normals_surface_gt"]["msae"] if section == "normals" else m["rmse_e3"]
                entry["scores"].setdefault(set_name, []).append((score, m["seconds"]))
    print(f"run {g + 1}/{size} done, {(time.time() - started) / 60:.1f} min", file=sys.stderr)
if dry_run == "--dry-run":
    sys.exit(0)
minutes = run_seconds / 60

def mean(xs):
    return sum(xs) / len(xs)

clouds = f"{int(points):,} points, 0.5 % and 1 % noise (a set's mean is over both levels' clouds)" if points else "20,000 points, 1 % noise"
written = f"configs/baselines-pts{points}.yaml" if points else "configs/baselines.yaml"
md = ["## Baseline tuning on training meshes" + (f", {int(points):,} points each" if points else ""), "",
      f"Made by `{command_line}` (the runs took {minutes:.0f} minutes on {os.cpu_count()} cores). Clouds: seed 7, {clouds}"
      "; cad = " + ", ".join(open(f"{sets['cad']}.split.txt").read().split()) + "; smooth = " +
      ", ".join(open(f"{sets['smooth']}.split.txt").read().split()) + ". Score: the mean of the two sets' means, "
      "surface-GT MSAE (rad²) for the normal estimators, RMSE ×1e-3 for the filters. **bold**: chosen, written to "
      f"{written}.", ""]
best = {}
for (section, method), grid in grids.items():
    rows = []
    missing = []
    for g in range(len(grid)):
        entry = results.get((section, method, g))
        if not entry or set(entry["scores"]) != set(sets):
            missing.append(flow(grid[g]))  # --collect: not run yet
            continue
        per_set = {s: mean([v for v, _ in entry["scores"][s]]) for s in sets}
        seconds = mean([t for s in sets for _, t in entry["scores"][s]])
        rows.append((mean(list(per_set.values())), g, entry["configuration"], per_set, seconds))
    if not rows:
        continue
    winner = min(rows, key=lambda r: (r[0], r[1]))
    best[(section, method)] = (grid[winner[1]], winner)
    unit = "MSAE" if section == "normals" else "RMSE ×1e-3"
    digits = 4 if section == "normals" else 3
    md += [f"### {method} ({unit})", "", "| configuration | cad | smooth | score | seconds per cloud |", "|---|---|---|---|---|"]
    for score, g, configuration, per_set, seconds in rows:
        b = "**" if g == winner[1] else ""
        md.append(f"| {b}{configuration}{b} | {per_set['cad']:.{digits}f} | {per_set['smooth']:.{digits}f} | "
                  f"{b}{score:.{digits}f}{b} | {seconds:.1f} |")
    md += [f"| not run: `{m}` | – | – | – | – |" for m in missing]
    md.append("")
os.makedirs("docs/tuning", exist_ok=True)
grid_doc = f"docs/tuning/baselines-pts{points}.md" if points else "docs/tuning/baselines.md"
with open(grid_doc, "w") as f:
    f.write("\n".join(md))
if points:
    lines = [f"# bench/scan_benchmark's classical filters for clouds of about {int(points):,} points, chosen by",
             f"# `{command_line}`",
             f"# on training meshes with {int(points):,} area samples each, at 0.5 % and 1 % noise ({grid_doc}).",
             "# Keys as in configs/baselines.yaml; with no normals section the estimators keep their struct defaults.",
             "filters:"]
    lines += [f"  {m}: {flow(best[('filters', m)][0])}" for (s, m) in grids if ('filters', m) in best]
    with open(written, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {grid_doc} and {written}; the runs took {minutes:.1f} minutes", file=sys.stderr)
    sys.exit(0)

# The chosen points replace each method's line in configs/baselines.yaml; comments stay.
path = "configs/baselines.yaml"
lines = open(path).read().split("\n")
pending = dict(best)
section = None
for i, line in enumerate(lines):
    if re.match(r"^(normals|filters):", line):
        section = line.split(":")[0]
    m = re.match(r"^  ([a-z0-9+-]+): \{.*\}(\s*#.*)?$", line)
    if m and (section, m.group(1)) in pending:
        lines[i] = f"  {m.group(1)}: {flow(pending.pop((section, m.group(1)))[0])}{m.group(2) or ''}"
if pending:
    sys.exit(f"{path}: no one-line entry for {', '.join(m for _, m in pending)}")
with open(path, "w") as f:
    f.write("\n".join(lines))
print(f"wrote docs/tuning/baselines.md and {path}; the runs took {minutes:.1f} minutes", file=sys.stderr)
PY
