#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and
# runs it; any sanitizer report fails the run (halt_on_error, no recovery from UB). Slower than
# the Release build: about 8 minutes to build on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # the Debian packages, and the Release build the test of the CLI uses
sanitize="-fsanitize=address,undefined"
flags="-O1 -g $sanitize -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# The libraries are shared and the test plugins are MODULEs loaded with dlopen: every kind of
# link must carry the sanitizers, or a library ends up with unresolved __asan_*/__ubsan_*
# symbols. Configuring every time keeps an old cache from keeping old flags.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" \
      -DCMAKE_MODULE_LINKER_FLAGS="$sanitize" >/dev/null
cmake --build build-asan -j"${TRESTLE_JOBS:-2}" >build-asan/build.log 2>&1 || {
  grep -E -A3 "error" build-asan/build.log | head -60 >&2
  echo "sanitizer build failed; the full log is build-asan/build.log" >&2
  exit 1
}
cd build-asan
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --output-on-failure -j"${TRESTLE_JOBS:-2}"
