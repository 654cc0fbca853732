#!/usr/bin/env bash
# How thin a mesh's walls are against the noise: for 400 faces drawn with a fixed seed, the
# distance along the inward normal to the nearest face that faces the other way (a face centre
# within a cone of half-opening about 27° about the ray, widened by 2 σ), in units of
# σ = LEVEL × the bounding-box diagonal. Prints the 10 %, 25 % and 50 % quantiles per mesh. A
# wall a few σ thick cannot be told apart from its other side once noise of σ is added. Faces
# are compared by their centres, so the figure suits finely tessellated meshes; on one of a few
# large triangles an opposite centre often lies outside every cone, and the quantile reads inf.
#   scripts/wall_thickness.sh [LEVEL] MESH...   (a name from the datasets/get_meshes.sh cache, or an .off path)
set -euo pipefail
cd "$(dirname "$0")/.."
level=0.01
case "${1:-}" in [0-9]*) level=$1; shift ;; esac
[ $# -gt 0 ] || { echo "usage: scripts/wall_thickness.sh [LEVEL] MESH..." >&2; exit 2; }
cache=${DFNF_DATA:-$HOME/.cache/dfnf/data}/meshes
python3 - "$level" "$cache" "$@" <<'PY'
import math, os, random, sys
level, cache, names = float(sys.argv[1]), sys.argv[2], sys.argv[3:]

def load_off(path):
    rows = [l.split('#')[0].strip() for l in open(path)]
    rows = [r for r in rows if r]
    if not rows or not rows[0].startswith('OFF'):
        sys.exit(f"{path}: not an OFF file")
    header = rows[0][3:].split() or rows[1].split()
    start = 1 if rows[0][3:].split() else 2
    nv, nf = int(header[0]), int(header[1])
    verts = [tuple(map(float, rows[start + i].split()[:3])) for i in range(nv)]
    faces = []
    for i in range(nf):
        f = list(map(int, rows[start + nv + i].split()))
        faces += [(f[1], f[1 + k], f[2 + k]) for k in range(1, f[0] - 1)]  # fan of a polygon
    return verts, faces

for name in names:
    path = name if name.endswith('.off') else os.path.join(cache, name + '.off')
    if not os.path.exists(path):
        sys.exit(f"{path}: no such mesh (run datasets/get_meshes.sh)")
    verts, faces = load_off(path)
    lo = [min(v[i] for v in verts) for i in range(3)]
    hi = [max(v[i] for v in verts) for i in range(3)]
    sigma = level * math.dist(lo, hi)
    centres, normals = [], []
    for a, b, c in faces:
        p, q, r = verts[a], verts[b], verts[c]
        u = [q[i] - p[i] for i in range(3)]; w = [r[i] - p[i] for i in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        normals.append([x / length for x in n])
        centres.append([(p[i] + q[i] + r[i]) / 3 for i in range(3)])
    random.seed(1)
    thickness = []
    for i in random.sample(range(len(faces)), min(400, len(faces))):
        best = math.inf
        for j in range(len(faces)):
            if sum(normals[i][k] * normals[j][k] for k in range(3)) >= -0.9:
                continue
            d = [centres[j][k] - centres[i][k] for k in range(3)]
            along = -sum(d[k] * normals[i][k] for k in range(3))
            lateral = math.sqrt(max(0.0, sum(x * x for x in d) - along * along))
            if along > 0 and lateral < 0.5 * along + 2 * sigma:
                best = min(best, along)
        thickness.append(best / sigma)
    thickness.sort()
    q = lambda share: thickness[int(share * len(thickness))]
    print(f"{name}: wall thickness / sigma  10 %: {q(0.1):.1f}  25 %: {q(0.25):.1f}  50 %: {q(0.5):.1f}")
PY
