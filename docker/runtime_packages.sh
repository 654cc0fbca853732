#!/usr/bin/env bash
# Prints, one per line, the Debian packages that own the shared libraries the given binaries
# load directly (their ELF NEEDED entries, resolved by ldd, owned per dpkg -S): what the
# runtime stage of docker/Dockerfile installs; apt brings their own dependencies. OpenBLAS is
# added by name, since libtorch reaches it through the libblas.so.3 alternative, and so is
# the font the pictures use (render/font.h).
#   docker/runtime_packages.sh BINARY...
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: docker/runtime_packages.sh BINARY..." >&2; exit 2; }
{
  for binary in "$@"; do
    paths=$(ldd "$binary" | awk '/=> \// { print $1, $3 }')
    objdump -p "$binary" | awk '/NEEDED/ && $2 !~ /^ld-linux/ { print $2 }' | while read -r needed; do
      lib=$(awk -v n="$needed" '$1 == n { print $2 }' <<<"$paths")
      [ -n "$lib" ] || { echo "runtime_packages.sh: $binary needs $needed, which ldd does not find" >&2; exit 1; }
      dpkg -S "$lib" 2>/dev/null || dpkg -S "$(readlink -f "$lib")"
    done
  done | awk -F: '{ print $1 }'
  echo libopenblas0-openmp
  echo fonts-dejavu-core
} | grep -v -E '^(libc6|libgcc-s1|libstdc\+\+6)$' | sort -u
