#!/usr/bin/env bash
# Installs what dfnf needs, builds it, and runs the whole test suite.
#   scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
bash scripts/build.sh -DDFNF_BUILD_TESTS=ON
cd build
ctest --output-on-failure -j2
