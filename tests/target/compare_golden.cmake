# Fails when the committed golden vectors are not what the host's core computes.
execute_process(COMMAND ${GENERATOR} OUTPUT_VARIABLE fresh RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed: ${rc}")
endif()
file(READ ${COMMITTED} committed)
if(NOT fresh STREQUAL committed)
  message(FATAL_ERROR "tests/target/golden_vectors.hpp is stale: regenerate it with build/host/bin/halftruck_target_golden > tests/target/golden_vectors.hpp")
endif()
