#!/usr/bin/env bash
# Configures and builds dfnf into build/ (Release). Extra arguments go to CMake.
#   scripts/build.sh [-DDFNF_BUILD_TESTS=OFF ...]
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ -f build/CMakeCache.txt ] && ! grep -q "CMAKE_GENERATOR:INTERNAL=${generator[1]:-Unix Makefiles}" build/CMakeCache.txt; then
  rm -rf build   # a cache from another generator cannot be reused
fi
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
# 2 parallel jobs: a Torch or CGAL translation unit takes 1.5-2.6 GB to compile.
cmake --build build --parallel "${DFNF_JOBS:-2}"
