# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -DTRESTLE_BUILD_FUZZERS=ON -DTRESTLE_BUILD_TESTS=OFF \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" ...
# (scripts/run-fuzz.sh does it). The libraries carry the coverage instrumentation; the targets
# link libFuzzer's main.
foreach(target fuzz_deck_bytes fuzz_deck_mutation)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE trestle::elements trestle::io trestle::vbi trestle_warnings)
  target_compile_definitions(${target} PRIVATE FUZZ_FILE_ROOT="${PROJECT_SOURCE_DIR}/examples")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
