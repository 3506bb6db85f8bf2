#!/usr/bin/env bash
# trestle --root DIR: a deck or a study that reaches outside DIR is refused with one line
# naming the place and the path, exit 2, before the file is opened; inside DIR it runs.
# Usage: check_root.sh TRESTLE SOURCE WORK
set -u
trestle=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work/root"
fail() { echo "check_root: $*" >&2; exit 1; }

expect_refused() {  # expect_refused WHAT FILE:LINE:COL PATH -- ARGS...
  local what=$1 where=$2 path=$3; shift 4
  "$trestle" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit $rc, expected 2; stderr: $(cat "$work/err")"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$what: expected one line on stderr, got: $(cat "$work/err")"
  grep -qF "$where: cannot include: '$path' is outside $work/root" "$work/err" ||
    grep -qF "$where: '$path' is outside $work/root" "$work/err" ||
    fail "$what: expected '$where: ... '$path' is outside $work/root', got: $(cat "$work/err")"
}

for path in /etc/passwd ../../../../etc/hostname; do
  printf '<trestle version="1">\n<model><include file="%s"/></model>\n</trestle>\n' "$path" >"$work/root/deck.xml"
  expect_refused "check --root, include of $path" "$work/root/deck.xml:2:17" "$path" -- check --root "$work/root" "$work/root/deck.xml"
  # The study reads its deck and the deck's includes under the same root.
  printf '<study version="1" name="s" deck="%s">\n<parameter name="x" element="//node" attribute="x" values="1"/>\n<result name="u" history="u"/>\n</study>\n' "$path" >"$work/root/study.xml"
  expect_refused "study --root, deck $path" "$work/root/study.xml:1:29" "$path" -- study --root "$work/root" "$work/root/study.xml" --out "$work/out-study"
done

# The shipped crossing reads its vehicle from examples/vehicles: refused under examples/seed-lab,
# read under examples.
"$trestle" check --root "$source/examples/seed-lab" "$source/examples/seed-lab/lab-crossing.xml" >"$work/out" 2>"$work/err"
[ $? -eq 2 ] && grep -q "seed-lab-vehicle.xml' is outside" "$work/err" || fail "lab crossing under examples/seed-lab: $(cat "$work/err")"
"$trestle" check --root "$source/examples" "$source/examples/seed-lab/lab-crossing.xml" >"$work/out" 2>"$work/err" ||
  fail "lab crossing under examples: $(cat "$work/err")"
echo "check_root: ok"
