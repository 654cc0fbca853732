#!/usr/bin/env bash
# Installs Debian's libcgal-demo package (if needed) and extracts its real meshes and point sets
# into the dfnf cache: data/meshes/*.off and data/points_3/*.
#
#   datasets/get_meshes.sh            # extracts into $DFNF_CACHE (default: $XDG_CACHE_HOME/dfnf or ~/.cache/dfnf)
#   DFNF_CACHE=/some/dir datasets/get_meshes.sh
#
# Prints the cache folder on its last line. Idempotent: an existing extraction is kept.
set -euo pipefail

cache="${DFNF_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/dfnf}"
archive=/usr/share/doc/libcgal-dev/data.tar.gz

if [ ! -f "$archive" ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  echo "get_meshes.sh: installing libcgal-demo" >&2
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends libcgal-demo >&2
fi
[ -f "$archive" ] || { echo "get_meshes.sh: $archive not found after installing libcgal-demo" >&2; exit 1; }

if [ ! -f "$cache/data/.complete" ]; then
  mkdir -p "$cache"
  tmp=$(mktemp -d "$cache/.extract.XXXXXX")
  trap 'rm -rf "$tmp"' EXIT
  tar -xzf "$archive" -C "$tmp" data/meshes data/points_3
  rm -rf "$cache/data"
  mv "$tmp/data" "$cache/data"      # atomic: a half extraction never looks complete
  touch "$cache/data/.complete"
  echo "get_meshes.sh: extracted $(ls "$cache/data/meshes" | wc -l) meshes into $cache/data" >&2
fi
echo "$cache"
