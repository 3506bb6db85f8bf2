#!/usr/bin/env bash
# A signal while a deck is read or its model built (no time loop polls then) must end the
# process at once with exit status 128 + signal: neither SIGTERM nor the first SIGINT may be
# left waiting for the end of a build that takes many seconds.
# Usage: check_interrupt_reading.sh TRESTLE WORK_DIR
set -euo pipefail
trestle=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

# A grillage of 270,000 nodes: reading, building and numbering it takes several seconds.
deck=$work/big.xml
cat >"$deck" <<'XML'
<trestle version="1" title="a slow deck to read"><model dimension="3">
  <material id="s" E="2e11" nu="0.3" density="7850"/>
  <grillage id="g" length="300" width="8" n_lines="9" n_div="30000" thickness="0.2" material="s">
    <support x="0" type="pin"/><support x="300" type="roller"/>
  </grillage>
</model></trestle>
XML

check_signal() {  # command signal expected_status
  local command=$1 signal=$2 expected=$3 status=0
  local start=$(date +%s.%N)
  "$trestle" "$command" "$deck" >"$work/$command-$signal.out" 2>&1 &
  local pid=$!
  sleep 1
  kill -0 "$pid" 2>/dev/null || { echo "FAIL: '$command' finished within 1 s: the deck is too small to test this"; exit 1; }
  kill -s "$signal" "$pid"
  wait "$pid" || status=$?
  local took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  [ "$status" -eq "$expected" ] ||
    { echo "FAIL: $command under SIG$signal gave exit status $status, expected $expected"; cat "$work/$command-$signal.out"; exit 1; }
  awk -v t="$took" 'BEGIN { exit !(t < 3) }' ||
    { echo "FAIL: $command under SIG$signal took $took s to stop"; exit 1; }
  echo "ok: $command, SIG$signal after 1 s -> exit $status after $took s"
}
check_signal check TERM 143
check_signal check INT 130
check_signal static TERM 143
check_signal modal INT 130
