# The test that rotviz_add_image_test registers (cmake -DROTVIZ_IMAGE_TEST_CONFIG=FILE -P this):
# render, then compare with the golden through `rotviz diff`, leaving the diff image on failure.
include("${ROTVIZ_IMAGE_TEST_CONFIG}")
file(REMOVE "${ROTVIZ_OUTPUT}" "${ROTVIZ_OUTPUT}.diff.png")
execute_process(COMMAND ${ROTVIZ_COMMAND} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  list(JOIN ROTVIZ_COMMAND " " shown)
  message(FATAL_ERROR "the render command failed (${status}): ${shown}")
endif()
if(NOT EXISTS "${ROTVIZ_OUTPUT}")
  message(FATAL_ERROR "the render command did not write ${ROTVIZ_OUTPUT}")
endif()
# Only the value 1 rewrites goldens (as in rotviz's own golden tests): 0 or another word runs
# the comparison.
if("$ENV{ROTVIZ_UPDATE_GOLDENS}" STREQUAL "1")
  get_filename_component(folder "${ROTVIZ_GOLDEN}" DIRECTORY)
  file(MAKE_DIRECTORY "${folder}")
  file(COPY_FILE "${ROTVIZ_OUTPUT}" "${ROTVIZ_GOLDEN}")
  message(STATUS "golden rewritten: ${ROTVIZ_GOLDEN}")
  return()
endif()
if(NOT EXISTS "${ROTVIZ_GOLDEN}")
  message(FATAL_ERROR "no golden ${ROTVIZ_GOLDEN}: look at ${ROTVIZ_OUTPUT}, then run the test "
                      "with ROTVIZ_UPDATE_GOLDENS=1 to make it the golden")
endif()
execute_process(
  COMMAND "${ROTVIZ_EXECUTABLE}" diff "${ROTVIZ_GOLDEN}" "${ROTVIZ_OUTPUT}"
          --threshold "${ROTVIZ_THRESHOLD}" --max-diff-pixels "${ROTVIZ_MAX_DIFF_PIXELS}"
          --diff-out "${ROTVIZ_OUTPUT}.diff.png"
  RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE problem)
if(status EQUAL 0)
  file(REMOVE "${ROTVIZ_OUTPUT}.diff.png")
  message(STATUS "${report}")
elseif(status EQUAL 1)
  message(FATAL_ERROR "${report}${ROTVIZ_OUTPUT} differs from ${ROTVIZ_GOLDEN} beyond "
                      "${ROTVIZ_MAX_DIFF_PIXELS} pixels at threshold ${ROTVIZ_THRESHOLD}\n"
                      "  actual: ${ROTVIZ_OUTPUT}\n  diff:   ${ROTVIZ_OUTPUT}.diff.png")
else()
  message(FATAL_ERROR "rotviz diff could not compare: ${problem}")
endif()
