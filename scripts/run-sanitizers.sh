#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and
# runs it; any sanitizer report fails the run (halt_on_error). Slower than the Release build:
# about 8 minutes to build on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # the Debian packages, and the Release build the test of the CLI uses
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f build-asan/CMakeCache.txt ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS="$flags" \
        -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
cmake --build build-asan -j"${TRESTLE_JOBS:-2}" >build-asan/build.log 2>&1 || {
  grep -E -A3 "error" build-asan/build.log | head -60 >&2
  echo "sanitizer build failed; the full log is build-asan/build.log" >&2
  exit 1
}
cd build-asan
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j2
