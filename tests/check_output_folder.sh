#!/usr/bin/env bash
# The output folder under concurrent runs, kills and late signals (docs/robustness.md):
#  1. a second run into a folder in use is refused (exit 6), naming the holder;
#  2. a rerun killed with SIGKILL leaves no lock, none of the previous run's files, and a
#     marker without a result line (partial), with its frames listed in their .pvd;
#  3. a signal during the final writes gives exit 130 and a status that says so;
#  4. a second SIGINT during the final writes leaves no NAME.partial-PID, no frame outside its
#     .pvd, and a marker that says partial.
# Usage: check_output_folder.sh TRESTLE WORK_DIR
set -euo pipefail
trestle=$1 work=$2
rm -rf "$work" && mkdir -p "$work"

fail() { echo "FAIL: $*"; exit 1; }

# A 2D beam of 40 elements under a harmonic load at midspan, N_STEPS steps of 1e-5 s, one
# ParaView frame every FRAME_EVERY steps and a displacement history of RECORDED nodes.
beam_deck() {  # file title n_steps frame_every recorded
  local file=$1 title=$2 n_steps=$3 every=$4 recorded=$5
  {
    echo "<trestle version=\"1\" title=\"$title\"><model dimension=\"2\">"
    echo '<material id="s" E="2e11" nu="0.3" density="7850"/><section id="r" A="0.02" Iy="6.7e-5"/>'
    for i in $(seq 0 40); do echo "<node id=\"$i\" x=\"$(awk "BEGIN { print 0.25 * $i }")\"/>"; done
    for i in $(seq 0 39); do echo "<beam2d id=\"e$i\" n1=\"$i\" n2=\"$((i + 1))\" material=\"s\" section=\"r\"/>"; done
    echo '<fix node="0" dofs="ux uz"/><fix node="40" dofs="uz"/>'
    echo '<time_function id="h" type="harmonic" frequency="5"/><nodal_load node="20" fz="-1000" function="h"/>'
    echo "</model><analysis><transient dt=\"1e-5\" n_steps=\"$n_steps\"/></analysis><recorders>"
    for i in $(seq 1 "$recorded"); do echo "<node_history name=\"n$i\" node=\"$i\" dofs=\"uz ry\"/>"; done
    echo "<paraview every=\"$every\"/></recorders></trestle>"
  } >"$file"
}
beam_deck "$work/long.xml" "long run" 2000000 20000 1
beam_deck "$work/short.xml" "short run" 200 10 1
beam_deck "$work/wide.xml" "wide run" 20000 500 39

wait_for() {  # glob, up to 20 s
  for _ in $(seq 1 2000); do compgen -G "$1" >/dev/null && return 0; sleep 0.01; done
  fail "nothing matched $1 within 20 s"
}
result_of() { sed -n 's/^result: //p' "$1/trestle-run.txt"; }
no_temporaries() {
  if find "$1" -name '*.partial-*' | grep -q .; then fail "temporary files left: $(find "$1" -name '*.partial-*')"; fi
}
# Every frame file on disk is listed in its collection.
frames_listed() {
  local dir=$1/paraview pvd frame
  for pvd in "$dir"/*.pvd; do
    local series
    series=$(basename "$pvd" .pvd)
    for frame in "$dir/$series"/*.vt?; do
      [ -e "$frame" ] || continue
      grep -q "file=\"$series/$(basename "$frame")\"" "$pvd" || fail "$frame is not listed in $pvd"
    done
  done
}

# 1. Concurrent runs: the second is refused while the first holds the folder.
out=$work/shared
"$trestle" transient "$work/long.xml" --out "$out" >"$work/first.stdout" 2>"$work/first.stderr" &
first=$!
wait_for "$out/paraview/structure/structure_000001.vtu"
status=0
"$trestle" transient "$work/short.xml" --out "$out" >"$work/second.stdout" 2>"$work/second.stderr" || status=$?
[ "$status" -eq 6 ] || fail "the second run into a folder in use exited $status, expected 6"
[ "$(wc -l <"$work/second.stderr")" -eq 1 ] || fail "expected one line on stderr: $(cat "$work/second.stderr")"
grep -q "^trestle: output folder '$out' is in use by another trestle run (pid $first on $(hostname), started 20[0-9-]*T[0-9:]*Z: trestle transient $work/long.xml)" \
  "$work/second.stderr" || fail "the refusal does not name the holder: $(cat "$work/second.stderr")"
echo "ok: a second run into a folder in use is refused: $(cat "$work/second.stderr")"

# 2. The holder killed outright: no stale lock. A complete short run, then a long rerun killed
#    with SIGKILL: nothing of the short run is left, and the marker says partial.
kill -KILL "$first"
wait "$first" || true
"$trestle" transient "$work/short.xml" --out "$out" >/dev/null 2>"$work/short.stderr" || fail "the run after a killed one: $(cat "$work/short.stderr")"
[ "$(result_of "$out")" = complete ] || fail "a complete run's marker says '$(result_of "$out")'"
grep -q '^status: complete$' "$out/summary.md" || fail "summary.md of the short run"
"$trestle" transient "$work/long.xml" --out "$out" >/dev/null 2>&1 &
rerun=$!
# Until the rerun has cleared the folder and written two frames of its own.
for _ in $(seq 1 2000); do
  grep -q "^pid: $rerun$" "$out/trestle-run.txt" 2>/dev/null &&
    grep -q '^file: paraview/structure/structure_000002.vtu$' "$out/trestle-run.txt" && break
  sleep 0.01
done
kill -KILL "$rerun"
wait "$rerun" || true
[ -z "$(result_of "$out")" ] || fail "a killed run's marker has a result line"
grep -q "^pid: $rerun$" "$out/trestle-run.txt" || fail "the marker does not name the killed run"
for f in summary.md peaks.csv n1.csv; do [ ! -e "$out/$f" ] || fail "$f of the previous run is still there"; done
# The short run wrote 21 frames; the rerun was killed after 2 or 3 of its own.
[ "$(ls "$out/paraview/structure" | grep -c '\.vtu$')" -le 5 ] || fail "frames of the previous run are still there"
grep -q '^file: paraview/structure/structure_000001.vtu$' "$out/trestle-run.txt" || fail "the marker does not list the frames"
frames_listed "$out"
echo "ok: a killed rerun leaves its own frames, listed, a partial marker, and nothing of the run before"

# 3. SIGINT while the results are written (after the last step): exit 130, and the summary says
#    that the results are complete but the run was interrupted.
late=$work/late
"$trestle" transient "$work/wide.xml" --out "$late" --no-paraview >"$work/late.stdout" 2>"$work/late.stderr" &
pid=$!
wait_for "$late/n*.csv.partial-*"
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 130 ] || fail "a SIGINT during the final writes gave exit $status, expected 130"
grep -q '^status: interrupted by SIGINT after the results were complete$' "$late/summary.md" ||
  fail "summary.md: $(grep status: "$late/summary.md")"
grep -q 'interrupted by SIGINT after the results were complete; the results are in' "$late/late.stderr" 2>/dev/null ||
  grep -q 'interrupted by SIGINT after the results were complete; the results are in' "$work/late.stderr" ||
  fail "stderr: $(cat "$work/late.stderr")"
[ "$(result_of "$late")" = complete ] || fail "the marker of a run whose results are whole says '$(result_of "$late")'"
[ "$(wc -l <"$late/n39.csv")" -eq 20002 ] || fail "n39.csv is not complete"
no_temporaries "$late"
echo "ok: a SIGINT during the final writes: exit 130, $(grep status: "$late/summary.md")"

# 4. Two SIGINTs: the first during the steps, the second while the results are written.
twice=$work/twice
"$trestle" transient "$work/wide.xml" --out "$twice" >"$work/twice.stdout" 2>"$work/twice.stderr" &
pid=$!
wait_for "$twice/paraview/structure/structure_000030.vtu"
kill -INT "$pid"
wait_for "$twice/n*.csv.partial-*"
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 130 ] || fail "two SIGINTs gave exit $status, expected 130"
no_temporaries "$twice"
frames_listed "$twice"
[ "$(result_of "$twice")" = partial ] || fail "after a second SIGINT the marker says '$(result_of "$twice")'"
grep -q '^status: stopped at once by a second SIGINT' "$twice/trestle-run.txt" || fail "the marker does not say why"
echo "ok: a second SIGINT leaves no temporaries, every frame listed, and a partial marker"
