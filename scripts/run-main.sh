#!/usr/bin/env bash
# The main job: sets up, then runs the seed paper's lab plate (static and modal analysis),
# printing Trestle's results beside the paper's Table 3 and writing CSV files to out/seed-lab/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
deck=examples/seed-lab/lab-plate.xml
build/apps/trestle static "$deck" --out out/seed-lab/static
build/apps/trestle modal "$deck" --out out/seed-lab/modal
