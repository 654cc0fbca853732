#!/usr/bin/env bash
# Installs the build tree BUILD into a temporary prefix, configures and builds the consumer
# program of tests/package/consumer/ against it with find_package(dfnf), and runs it on a plane
# with Gaussian noise of σ = 0.01: it must read 4,000 points and a noise within 15 % of σ.
#   tests/package/consumer_test.sh BUILD
set -euo pipefail
build=$(cd "${1:?usage: consumer_test.sh BUILD}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# The consumer is compiled as the build was (a sanitized build's libraries need the sanitizer
# flags at link time too).
cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
cmake -S "$here/consumer" -B "$work/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE="$(cache CMAKE_BUILD_TYPE)" \
  -DCMAKE_CXX_COMPILER="$(cache CMAKE_CXX_COMPILER)" -DCMAKE_CXX_FLAGS="$(cache CMAKE_CXX_FLAGS)" \
  -DCMAKE_EXE_LINKER_FLAGS="$(cache CMAKE_EXE_LINKER_FLAGS)" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
awk 'BEGIN { srand(3); pi = atan2(0, -1);
  for (i = 0; i < 4000; i++) {
    u = rand(); v = rand(); z = 0.01 * sqrt(-2 * log(1 - rand())) * cos(2 * pi * rand());
    printf "%.6f %.6f %.6f\n", u, v, z } }' > "$work/plane.xyz"
out=$("$work/consumer/cloud_noise" "$work/plane.xyz")
echo "$out"
awk '{ if ($1 != "points" || $2 != 4000 || $4 < 0.0085 || $4 > 0.0115) exit 1 }' <<<"$out" \
  || { echo "consumer_test.sh: expected 4000 points and noise 0.01 ± 15 %" >&2; exit 1; }
[ -x "$work/prefix/bin/dfnf-eval" ] && [ -f "$work/prefix/share/dfnf/configs/infer.yaml" ] \
  || { echo "consumer_test.sh: the tools or configs were not installed" >&2; exit 1; }
echo "consumer_test.sh: a program built against the installed package reads and measures a cloud"
