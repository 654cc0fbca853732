#!/usr/bin/env bash
# Runs a command and samples its memory every SECONDS (default 15): one line per sample with
# the time, VmHWM and VmRSS (kB) and the last progress line the command printed. The
# command's own output goes to LOG, the samples to LOG.memory; the exit status is the
# command's. The samples are of that process itself, not of its children: give the binary,
# not a wrapper. Used for docs/performance.md's tiled rows:
#   scripts/sample_memory.sh out.log build/infer/dfnf-infer -i c5000000.ply -o out.ply --tile-points 500000
# env DFNF_SAMPLE_SECONDS: the sampling period.
set -uo pipefail
log=${1:?usage: scripts/sample_memory.sh LOG COMMAND [ARGS...]}
shift
[ $# -gt 0 ] || { echo "sample_memory.sh: no command given" >&2; exit 2; }
period=${DFNF_SAMPLE_SECONDS:-15}
"$@" > "$log" 2>&1 &
pid=$!
: > "$log.memory"
while kill -0 "$pid" 2>/dev/null; do
  memory=$(grep -E '^(VmHWM|VmRSS)' "/proc/$pid/status" 2>/dev/null | tr -s ' \t\n' ' ')
  progress=$(tail -c 400 "$log" | tr '\r' '\n' | grep -a . | tail -1)
  echo "$(date +%T) $memory $progress" >> "$log.memory"
  sleep "$period"
done
wait "$pid"
status=$?
echo "$(date +%T) exit $status" >> "$log.memory"
exit "$status"
