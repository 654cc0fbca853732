#!/usr/bin/env bash
# Installs what dfnf needs, builds it, and runs the whole test suite.
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   the same suite built with ASan and UBSan in build-sanitize/
#                                (any report fails the run; .ci/run runs both)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash datasets/get_meshes.sh >/dev/null
if [ "${1:-}" = "--sanitize" ]; then
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  # -g1: line tables only, so that reports keep their files and lines; full -g takes a third
  # longer to build and twice the disk (docs/testing.md).
  DFNF_BUILD_DIR=build-sanitize DFNF_BUILD_TYPE=RelWithDebInfo bash scripts/build.sh -DDFNF_BUILD_TESTS=ON \
    -DDFNF_BUILD_BENCH=OFF "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
  cd build-sanitize
  # LibTorch keeps allocations alive until exit, which LeakSanitizer would report as leaks.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # The procedural CAD cases (CGAL's exact corefinement) have not yet run under the sanitizers;
  # until they have, they run in the Release pass only.
  ctest --output-on-failure -j2 --timeout 1800 -E "procedural (CAD|shapes join)"
else
  bash scripts/build.sh -DDFNF_BUILD_TESTS=ON
  cd build
  ctest --output-on-failure -j2
fi
