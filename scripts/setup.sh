#!/usr/bin/env bash
# Installs every Debian package dfnf needs. Idempotent; run as root (or with sudo) on Debian 12.
# Nothing is downloaded from anywhere but Debian's archive.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libtorch-dev libgloo-dev            # learning layer, c10d/Gloo headers
  libopenblas0-openmp                 # optimized BLAS behind libblas.so.3 (docs/platform.md)
  libeigen3-dev libcgal-dev libtbb-dev libgmp-dev libmpfr-dev
  libnanoflann-dev
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev libstb-dev
  nlohmann-json3-dev libssl-dev      # JSON reports and manifests, SHA-256 checksums
  libfreetype-dev fonts-dejavu-core  # the text in the pictures
  catch2
  libcgal-demo                        # the real meshes (data.tar.gz)
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup.sh: run as root or install sudo" >&2; exit 1; }
  SUDO=sudo
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#PACKAGES[@]} packages present"
fi

# libtorch links libblas.so.3; make sure the alternative points at OpenBLAS, not the reference BLAS.
alt=libblas.so.3-x86_64-linux-gnu
openblas=$(update-alternatives --list "$alt" 2>/dev/null | grep -m1 openblas-openmp || true)
if [ -n "$openblas" ] && [ "$(readlink -f /etc/alternatives/$alt)" != "$(readlink -f "$openblas")" ]; then
  $SUDO update-alternatives --set "$alt" "$openblas"
fi
echo "setup.sh: libblas.so.3 -> $(readlink -f /etc/alternatives/$alt 2>/dev/null || echo unknown)"
