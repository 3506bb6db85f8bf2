#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd "${TRESTLE_BUILD_DIR:-build}"
ctest --output-on-failure -j2
