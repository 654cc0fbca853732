#!/usr/bin/env bash
# Configures and builds dfnf into build/ (Release; DFNF_BUILD_DIR and DFNF_BUILD_TYPE change
# them). Extra arguments go to CMake.
#   scripts/build.sh [-DDFNF_BUILD_TESTS=OFF ...]
set -euo pipefail
cd "$(dirname "$0")/.."
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
dir=${DFNF_BUILD_DIR:-build}
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q "CMAKE_GENERATOR:INTERNAL=${generator[1]:-Unix Makefiles}" "$dir/CMakeCache.txt"; then
  rm -rf "$dir"   # a cache from another generator cannot be reused
fi
cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="${DFNF_BUILD_TYPE:-Release}" "$@"
# 2 parallel jobs: a Torch or CGAL translation unit takes 1.5-2.6 GB to compile.
cmake --build "$dir" --parallel "${DFNF_JOBS:-2}"
