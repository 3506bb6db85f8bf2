#!/usr/bin/env bash
# trestle transient and trestle run, interrupted: SIGINT (or SIGTERM) a second into a long run
# must stop it at the end of a step with exit status 128 + signal, a summary that says where
# it stopped, and every CSV file complete (a header and whole rows of the same width).
# Usage: check_interrupt.sh TRESTLE SOURCE_DIR WORK_DIR
set -euo pipefail
trestle=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"

# A 2D beam that takes minutes to run: 2e6 steps of a 40-element beam under a harmonic load.
deck=$work/long.xml
{
  echo '<trestle version="1" title="long run"><model dimension="2">'
  echo '<material id="s" E="2e11" nu="0.3" density="7850"/><section id="r" A="0.02" Iy="6.7e-5"/>'
  for i in $(seq 0 40); do echo "<node id=\"$i\" x=\"$(awk "BEGIN { print 0.25 * $i }")\"/>"; done
  for i in $(seq 0 39); do echo "<beam2d id=\"e$i\" n1=\"$i\" n2=\"$((i + 1))\" material=\"s\" section=\"r\"/>"; done
  echo '<fix node="0" dofs="ux uz"/><fix node="40" dofs="uz"/>'
  echo '<time_function id="h" type="harmonic" frequency="5"/><nodal_load node="20" fz="-1000" function="h"/>'
  echo '</model><analysis><transient dt="1e-5" n_steps="2000000"/></analysis>'
  echo '<recorders><node_history name="mid" node="20" dofs="uz"/><paraview every="20000"/></recorders></trestle>'
} >"$deck"

check_run() {  # signal expected_status out_dir
  local signal=$1 expected=$2 out=$3 status=0
  "$trestle" transient "$deck" --out "$out" >"$out.stdout" 2>"$out.stderr" &
  local pid=$!
  # Wait until the run is stepping (its first ParaView frame is written), then signal it.
  for _ in $(seq 1 200); do [ -e "$out/paraview/structure/structure_000001.vtu" ] && break; sleep 0.1; done
  kill -s "$signal" "$pid"
  wait "$pid" || status=$?
  [ "$status" -eq "$expected" ] || { echo "FAIL: $signal gave exit status $status, expected $expected"; cat "$out.stderr"; exit 1; }
  grep -q "interrupted by SIG$signal at step [0-9]*, t = " "$out.stderr" ||
    { echo "FAIL: stderr does not say where the run stopped:"; cat "$out.stderr"; exit 1; }
  grep -q "^status: interrupted by SIG$signal at step " "$out/summary.md" ||
    { echo "FAIL: summary.md does not say the run was interrupted:"; cat "$out/summary.md"; exit 1; }
  for csv in "$out"/*.csv; do
    [ "$(tail -c 1 "$csv" | od -An -c | tr -d ' ')" = '\n' ] || { echo "FAIL: $csv ends inside a row"; exit 1; }
    awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad || NR < 2 }' "$csv" ||
      { echo "FAIL: $csv has rows of different widths or no rows"; exit 1; }
  done
  [ "$(wc -l <"$out/mid.csv")" -gt 2 ] || { echo "FAIL: mid.csv has no history"; exit 1; }
  grep -q 'structure_000001.vtu' "$out/paraview/structure.pvd" || { echo "FAIL: no frames in structure.pvd"; exit 1; }
  if ls "$out"/*.partial-* "$out"/paraview/*.partial-* >/dev/null 2>&1; then echo "FAIL: temporary files left"; exit 1; fi
  echo "ok: $signal -> exit $status, $(grep -o 'interrupted by [^;]*' "$out.stderr")"
}
check_run INT 130 "$work/int"
check_run TERM 143 "$work/term"
