#!/usr/bin/env bash
# Fuzzes every reader (XYZ, PTS, CSV, PCD, PLY ascii/binary, OFF, OBJ, the YAML config, the model manifest)
# with libFuzzer under ASan and UBSan, SECONDS each (default 60). Seeds: tests/data/fuzz/TARGET;
# the corpus grows in build-fuzz/corpus/TARGET. An input that crashes is written to
# build-fuzz/crashes/TARGET/ and the script fails; keep it as a regression in
# tests/data/regressions/ (tests/io/fuzz_regressions_test.cpp reads every file there).
#   scripts/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(xyz pts csv pcd ply off obj yaml manifest)
bash scripts/setup.sh >/dev/null
# clang and its libFuzzer runtime (a separate package in Debian 12, only recommended by clang).
for pkg in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
    { echo "fuzz.sh: installing $pkg"; apt-get install -y -qq --no-install-recommends "$pkg"; }
done
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDFNF_BUILD_FUZZ=ON \
  -DDFNF_BUILD_LEARNING=OFF -DDFNF_BUILD_TESTS=OFF -DDFNF_BUILD_BENCH=OFF >/dev/null
ninja -C build-fuzz "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  echo "== fuzz_$t for ${seconds} s"
  if ! "build-fuzz/tests/fuzz/fuzz_$t" "build-fuzz/corpus/$t" "tests/data/fuzz/$t" -max_total_time="$seconds" \
      -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="build-fuzz/crashes/$t/" -print_final_stats=1 \
      2>"build-fuzz/fuzz_$t.log"; then
    echo "fuzz_$t: FOUND A CRASH, see build-fuzz/fuzz_$t.log and build-fuzz/crashes/$t/"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build-fuzz/fuzz_$t.log" | tr '\n' ' '
  echo
done
exit $status
