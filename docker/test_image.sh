#!/usr/bin/env bash
# Builds the runtime image of docker/Dockerfile and filters a small cloud with it, through a
# mounted folder as a user would. Skips (exit 0, with a message) where no Docker daemon runs.
#   docker/test_image.sh [TAG]        (default dfnf:test)
# env DFNF_DOCKER_NETWORK: the build's network (--network), e.g. host where the daemon has no
# bridge; the build stage installs its packages from Debian's archive.
set -euo pipefail
cd "$(dirname "$0")/.."
tag=${1:-dfnf:test}
if ! command -v docker >/dev/null || ! docker info >/dev/null 2>&1; then
  echo "docker/test_image.sh: skipped, no Docker daemon here"
  exit 0
fi
docker build ${DFNF_DOCKER_NETWORK:+--network "$DFNF_DOCKER_NETWORK"} -f docker/Dockerfile -t "$tag" .
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# 3,000 points of a unit sphere with 1 % noise, as x y z lines.
awk 'BEGIN { srand(5); pi = atan2(0, -1);
  for (i = 0; i < 3000; i++) {
    z = 2 * rand() - 1; t = 2 * pi * rand(); r = sqrt(1 - z * z); s = 1 + 0.01 * (rand() - 0.5);
    printf "%.6f %.6f %.6f\n", s * r * cos(t), s * r * sin(t), s * z } }' > "$work/sphere.xyz"
docker run --rm -v "$work":/data "$tag" -i /data/sphere.xyz -o /data/sphere_filtered.ply
grep -q -a "^element vertex 3000" "$work/sphere_filtered.ply" \
  || { echo "docker/test_image.sh: the image wrote no 3,000-point PLY" >&2; exit 1; }
docker run --rm --entrypoint dfnf-info "$tag" --check /usr/local/share/dfnf/models/default
echo "docker/test_image.sh: the image filters a cloud through a mounted folder"
