#!/usr/bin/env bash
# The main job: sets up, then runs the seed paper's lab model: the static and modal analysis of
# the lab plate beside the paper's Table 3, the lab vehicle's crossing at 1.0 m/s
# (vehicle-bridge interaction), then the paper's parameter studies and the validation report
# out/validation/seed-lab.md. Results go to out/; no tracked file is rewritten.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/apps/trestle static examples/seed-lab/lab-plate.xml --out out/seed-lab/static
build/apps/trestle modal examples/seed-lab/lab-plate.xml --out out/seed-lab/modal
build/apps/trestle run examples/seed-lab/lab-crossing.xml --out out/seed-lab/crossing
echo
scripts/seed-lab-report.sh
echo
echo "Results: out/seed-lab/static, out/seed-lab/modal, out/seed-lab/crossing (summary.md, CSV histories)"
echo "ParaView: out/seed-lab/crossing/paraview/*.pvd and out/seed-lab/modal/paraview/ (see examples/paraview/README.md)"
echo "Validation report against the seed paper: out/validation/seed-lab.md (studies and runs in out/seed-lab/report;"
echo "  the committed docs/validation/seed-lab.md is its copy: scripts/seed-lab-report.sh --out docs/validation)"
