#!/usr/bin/env bash
# A run whose disk fills: the error names the file and says "No space left on device", the run
# stops, the histories and the summary are still written (the run set room aside for them),
# and the marker says partial. The disk is a small tmpfs, mounted in a mount namespace of the
# test's own (root, as in CI); elsewhere the test says it is skipped.
# Usage: check_full_disk.sh TRESTLE WORK_DIR
set -euo pipefail
trestle=$1 work=$2
if [ "${TRESTLE_IN_NAMESPACE:-}" != 1 ]; then
  rm -rf "$work" && mkdir -p "$work"
  if ! unshare -m true 2>/dev/null; then echo "skipped: cannot make a mount namespace (not root?)"; exit 0; fi
  exec env TRESTLE_IN_NAMESPACE=1 unshare -m --propagation private bash "$0" "$@"
fi

fail() { echo "FAIL: $*"; exit 1; }

# The beam of tests/check_output_folder.sh: 40 elements, 1e-5 s steps, a history of node 1.
beam_deck() {  # file n_steps frame_every
  {
    echo '<trestle version="1" title="full disk"><model dimension="2">'
    echo '<material id="s" E="2e11" nu="0.3" density="7850"/><section id="r" A="0.02" Iy="6.7e-5"/>'
    for i in $(seq 0 40); do echo "<node id=\"$i\" x=\"$(awk "BEGIN { print 0.25 * $i }")\"/>"; done
    for i in $(seq 0 39); do echo "<beam2d id=\"e$i\" n1=\"$i\" n2=\"$((i + 1))\" material=\"s\" section=\"r\"/>"; done
    echo '<fix node="0" dofs="ux uz"/><fix node="40" dofs="uz"/>'
    echo '<time_function id="h" type="harmonic" frequency="5"/><nodal_load node="20" fz="-1000" function="h"/>'
    echo "</model><analysis><transient dt=\"1e-5\" n_steps=\"$2\"/></analysis><recorders>"
    echo "<node_history name=\"n1\" node=\"1\" dofs=\"uz ry\"/><paraview every=\"$3\"/></recorders></trestle>"
  } >"$1"
}

disk=$work/disk
mkdir -p "$disk"
mount -t tmpfs -o size=512k tmpfs "$disk" || { echo "skipped: cannot mount a tmpfs"; exit 0; }
trap 'umount "$disk"' EXIT

whole_csv() {  # every row as wide as the header, and at least two rows
  [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1 ends inside a row"
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad || NR < 3 }' "$1" || fail "$1 is not whole"
}
no_temporaries() {
  if find "$1" -name '*.partial-*' | grep -q .; then fail "temporary files left: $(find "$1" -name '*.partial-*')"; fi
}

# 1. The frames fill the disk during the steps (100 frames of 5-9 KB): the run stops there.
beam_deck "$work/frames.xml" 500 5
out=$disk/frames
status=0
"$trestle" transient "$work/frames.xml" --out "$out" >"$work/frames.stdout" 2>"$work/frames.stderr" || status=$?
[ "$status" -eq 1 ] || fail "a full disk gave exit $status, expected 1: $(cat "$work/frames.stderr")"
# The frame, or the collection rewritten after it (both are the series' files).
grep -Eq "^trestle: error: cannot write '$out/paraview/structure(/structure_[0-9]+\.vtu|\.pvd)': No space left on device$" \
  "$work/frames.stderr" || fail "stderr does not say the disk is full: $(cat "$work/frames.stderr")"
whole_csv "$out/n1.csv"
rows=$(($(wc -l <"$out/n1.csv") - 1))
[ "$rows" -lt 501 ] || fail "n1.csv has all $rows rows: the disk did not fill"
grep -Eq "^status: failed: cannot write '.*structure(/structure_[0-9]+\.vtu|\.pvd)': No space left on device$" "$out/summary.md" ||
  fail "summary.md: $(cat "$out/summary.md")"
grep -q '^result: partial$' "$out/trestle-run.txt" || fail "the marker does not say partial"
no_temporaries "$out"
for frame in "$out"/paraview/structure/*.vtu; do
  grep -q "file=\"structure/$(basename "$frame")\"" "$out/paraview/structure.pvd" || fail "$frame is not in structure.pvd"
done
echo "ok: frames filled the disk at step $((rows - 1)): $(cat "$work/frames.stderr"); n1.csv ($rows rows), peaks.csv, summary.md kept"
rm -rf "$out"

# 2. No frames, but histories larger than the disk: a warning before the run, and then every
#    file that fits (peaks.csv, summary.md) is written, the one that does not is named.
beam_deck "$work/long.xml" 20000 1000
out=$disk/histories
status=0
"$trestle" transient "$work/long.xml" --out "$out" --no-paraview >"$work/long.stdout" 2>"$work/long.stderr" || status=$?
[ "$status" -eq 1 ] || fail "histories larger than the disk gave exit $status, expected 1"
grep -q "^trestle: warning: cannot set aside .* in '$out' for the histories and the summary" "$work/long.stderr" ||
  fail "no warning before the run: $(cat "$work/long.stderr")"
grep -q "^trestle: error: cannot write '$out/n1.csv': No space left on device$" "$work/long.stderr" ||
  fail "stderr: $(cat "$work/long.stderr")"
[ ! -e "$out/n1.csv" ] || fail "a half-written n1.csv"
whole_csv "$out/peaks.csv"
grep -q "^status: failed: cannot write '$out/n1.csv': No space left on device$" "$out/summary.md" ||
  fail "summary.md: $(cat "$out/summary.md" 2>&1)"
grep -q '^result: partial$' "$out/trestle-run.txt" || fail "the marker does not say partial"
no_temporaries "$out"
echo "ok: histories larger than the disk: $(tail -1 "$work/long.stderr"); peaks.csv and summary.md kept"
