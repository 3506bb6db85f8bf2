#!/usr/bin/env bash
# The committed validation report (docs/validation/seed-lab.md and its plots) must be what the
# code makes now, byte for byte: a change to the program that moves a number or a curve of the
# report fails here until the report is regenerated deliberately
# (scripts/seed-lab-report.sh --out docs/validation). The main job writes its own copy under
# out/ and leaves the tracked files alone.
# Usage: check_seed_lab_report.sh TRESTLE SOURCE_DIR WORK_DIR
set -euo pipefail
trestle=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
TRESTLE=$trestle "$source/scripts/seed-lab-report.sh" --runs "$work/runs" --out "$work/report" >"$work/log" 2>&1 ||
  { echo "FAIL: seed-lab-report.sh failed:"; tail -20 "$work/log"; exit 1; }
committed=$source/docs/validation
status=0
for png in "$committed"/seed-lab/*.png; do
  fresh=$work/report/seed-lab/$(basename "$png")
  cmp -s "$png" "$fresh" || { echo "FAIL: $png differs from a fresh report's ($fresh)"; status=1; }
done
[ "$(ls "$work/report/seed-lab" | wc -l)" -eq "$(ls "$committed/seed-lab" | wc -l)" ] ||
  { echo "FAIL: the fresh report has other plots than the committed one"; status=1; }
# The report names its runs folder, the one thing that differs by where it ran.
if ! diff <(grep -v '^Runs folder: ' "$committed/seed-lab.md") <(grep -v '^Runs folder: ' "$work/report/seed-lab.md"); then
  echo "FAIL: docs/validation/seed-lab.md differs from a fresh report (above)"
  status=1
fi
[ $status -eq 0 ] && echo "ok: the committed seed-lab report is what the code makes now"
exit $status
