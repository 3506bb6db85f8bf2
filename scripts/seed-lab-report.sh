#!/usr/bin/env bash
# Runs every Trestle analysis that docs/validation/seed-lab.md compares with the seed paper
# (its Tables 3, 4, 6-11 and Figs. 13-15), then writes the report with
# docs/validation/make_seed_lab_report.py. Run from anywhere after the build:
#
#   scripts/seed-lab-report.sh [--runs DIR] [--out DIR] [--report-only]
#
#   --runs DIR      where the analyses write their CSVs (default out/seed-lab/report)
#   --out DIR       where the report goes: seed-lab.md, seed-lab/*.png (default
#                   out/validation; `--out docs/validation` regenerates the committed
#                   report, which tests/check_seed_lab_report.sh holds to what the code makes)
#   --report-only   skip the analyses and rebuild the report from an earlier --runs DIR
#
# Relative paths are taken from the repository root.
#
# Environment: TRESTLE (default build/apps/trestle, or $TRESTLE_BUILD_DIR/apps/trestle) and
# PYTHON (default /usr/bin/python3, which must have matplotlib: Debian's python3-matplotlib).
set -euo pipefail
cd "$(dirname "$0")/.."

runs=out/seed-lab/report
out=out/validation
report_only=0
while [[ $# -gt 0 ]]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --out) out="$2"; shift 2 ;;
        --report-only) report_only=1; shift ;;
        -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) echo "seed-lab-report.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
    esac
done

trestle="${TRESTLE:-${TRESTLE_BUILD_DIR:-build}/apps/trestle}"
python="${PYTHON:-/usr/bin/python3}"
lab=examples/seed-lab

if [[ $report_only -eq 0 ]]; then
    if [[ ! -x "$trestle" ]]; then
        echo "seed-lab-report.sh: no Trestle executable at '$trestle' (build first, or set TRESTLE)" >&2
        exit 1
    fi
    mkdir -p "$runs"

    # Table 3: static deflection under the deck's 120 N at midspan, and the modes.
    "$trestle" static "$lab/lab-plate.xml" --out "$runs/static"
    "$trestle" modal "$lab/lab-plate.xml" --out "$runs/modal"

    # Tables 4, 6-11: one study per table group; each writes $runs/studies/<name>.csv.
    for study in speed mass lane support; do
        # A study whose cases fail still writes its table (status "failed: ..."), which the
        # report shows; so a non-zero exit only stops us if the table is missing.
        rm -f "$runs/studies/$study.csv"
        if ! "$trestle" study "$lab/studies/$study.xml" --out "$runs/studies"; then
            echo "seed-lab-report.sh: warning: 'trestle study' of $study.xml exited with an error" >&2
        fi
        if [[ ! -f "$runs/studies/$study.csv" ]]; then
            echo "seed-lab-report.sh: 'trestle study' did not write $runs/studies/$study.csv" >&2
            exit 1
        fi
    done

    # Figs. 13-15: full time histories of the crossing at the paper's three speeds. The 0.5 and
    # 1.5 m/s decks are copies of lab-crossing.xml (1.0 m/s, 4.5 s) with the speed and the
    # duration changed; they must sit next to it because includes are relative to the deck.
    # The duration keeps the 4.0 m the vehicle travels in 4.0 s at 1.0 m/s, plus 0.5 s.
    tmp_decks=()
    cleanup() { if [[ ${#tmp_decks[@]} -gt 0 ]]; then rm -f "${tmp_decks[@]}"; fi; }
    trap cleanup EXIT
    for v in 0.5 1.0 1.5; do
        deck="$lab/lab-crossing.xml"
        if [[ "$v" != "1.0" ]]; then
            duration=$(awk -v v="$v" 'BEGIN { printf "%.3f", 4.0 / v + 0.5 }')
            deck=$(mktemp "$lab/.report-crossing-v$v-XXXXXX.xml")
            tmp_decks+=("$deck")
            sed -e "s/speed=\"1\.0\"/speed=\"$v\"/" \
                -e "s/duration=\"4\.5\"/duration=\"$duration\"/" \
                -e "s/at 1\.0 m\/s/at $v m\/s/" "$lab/lab-crossing.xml" > "$deck"
            if ! grep -q "speed=\"$v\"" "$deck" || ! grep -q "duration=\"$duration\"" "$deck"; then
                echo "seed-lab-report.sh: could not set speed $v m/s in a copy of lab-crossing.xml" \
                     "(its speed=\"1.0\" or duration=\"4.5\" changed?)" >&2
                exit 1
            fi
        fi
        "$trestle" run "$deck" --out "$runs/histories/v$v" --no-paraview
    done
    cleanup
    tmp_decks=()
fi

"$python" docs/validation/make_seed_lab_report.py \
    --runs "$runs" --out "$out" \
    --paper "$lab/paper-values.csv" \
    --template docs/validation/seed-lab.template.md

echo "seed-lab-report.sh: report written to $out/seed-lab.md (plots in $out/seed-lab/), runs in $runs"
