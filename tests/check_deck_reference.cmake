# Fails when docs/deck-reference.md differs from `trestle schema`.
execute_process(COMMAND ${TRESTLE} schema OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "trestle schema failed with exit code ${rc}")
endif()
file(READ ${COMMITTED} committed)
if(NOT generated STREQUAL committed)
  message(FATAL_ERROR "docs/deck-reference.md is stale: regenerate it with\n"
                      "  build/apps/trestle schema --out docs/deck-reference.md")
endif()
