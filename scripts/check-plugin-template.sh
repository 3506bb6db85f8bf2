#!/usr/bin/env bash
# Installs Trestle from the Release build into a temporary prefix, builds the out-of-tree
# examples/plugin-template against it (find_package(Trestle) and nothing else) and runs its
# test: the installed package is all a plugin author needs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # the Debian packages and the Release build to install
build_dir=${TRESTLE_BUILD_DIR:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build_dir" --prefix "$tmp/prefix" >/dev/null
cmake -S examples/plugin-template -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/build" -j"${TRESTLE_JOBS:-2}" >/dev/null
cd "$tmp/build"
ctest --output-on-failure
