#!/usr/bin/env bash
# Builds the three libFuzzer targets of tests/fuzz with clang (AddressSanitizer, UBSan, leak
# detection) in build-fuzz/ and runs each for a bounded time from the seed corpus of example
# decks: the two deck-reading targets for TRESTLE_FUZZ_SECONDS (default 60) each, the
# end-to-end one (analyses and writers) for twice that, 4 minutes in all by default. Fails on
# any crash, leak, hang (10 s an input), undefined behaviour or exception other than
# Trestle's typed errors; prints the executions and libFuzzer's covered edges.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${TRESTLE_FUZZ_SECONDS:-60}
if ! command -v clang++ >/dev/null; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "run-fuzz: installing clang"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends clang llvm >/dev/null
fi
sanitize="-fsanitize=address,undefined"
launcher=""
command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
CC=clang CXX=clang++ cmake -S . -B build-fuzz $launcher -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRESTLE_BUILD_TESTS=OFF \
  -DTRESTLE_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="-O1 -g -fsanitize=fuzzer-no-link $sanitize -fno-sanitize-recover=undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" -DCMAKE_EXE_LINKER_FLAGS="$sanitize" >/dev/null
mkdir -p build-fuzz
cmake --build build-fuzz -j"${TRESTLE_JOBS:-2}" --target fuzz_deck_bytes fuzz_deck_mutation fuzz_end_to_end >build-fuzz/build.log 2>&1 || {
  grep -E -A3 "error" build-fuzz/build.log | head -60 >&2
  echo "fuzz build failed; the full log is build-fuzz/build.log" >&2
  exit 1
}
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
status=0
for target in fuzz_deck_bytes fuzz_deck_mutation fuzz_end_to_end; do
  work=build-fuzz/$target
  budget=$seconds
  [ "$target" = fuzz_end_to_end ] && budget=$((2 * seconds))
  mkdir -p "$work/corpus" "$work/findings"
  # The seed corpus is read, the new inputs go to the target's own corpus (not committed).
  if ! build-fuzz/tests/fuzz/$target "$work/corpus" tests/fuzz/corpus -max_total_time="$budget" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$work/findings/" -print_final_stats=1 \
       >"$work/log" 2>&1; then
    status=1
    echo "run-fuzz: $target FOUND A PROBLEM; the input is in $work/findings/, the log in $work/log:" >&2
    grep -E "ERROR|SUMMARY|runtime error|terminate|Test unit written" "$work/log" | head -20 >&2
  fi
  runs=$(grep -E "stat::number_of_executed_units" "$work/log" | awk '{print $2}')
  edges=$(grep -oE "cov: [0-9]+" "$work/log" | tail -1 | awk '{print $2}')
  echo "run-fuzz: $target: ${runs:-?} executions in ${budget} s, ${edges:-?} edges covered, corpus $(ls "$work/corpus" | wc -l) inputs"
done
exit $status
