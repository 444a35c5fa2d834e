# rotviz_add_image_test(NAME <name> COMMAND <command...> OUTPUT <png> GOLDEN <png>
#                       [MAX_DIFF_PIXELS <n>] [THRESHOLD <t>] [WORKING_DIRECTORY <dir>])
#
# Registers a CTest test that runs COMMAND, which must write OUTPUT, and then compares OUTPUT
# with GOLDEN the way `rotviz diff` does: pixelmatch's per-pixel test at THRESHOLD (default
# 0.1), anti-aliased pixels not counted; it passes with at most MAX_DIFF_PIXELS differing
# pixels (default 0). When it fails, the diff image (differing pixels red on a faded copy) is
# left beside OUTPUT as <OUTPUT>.diff.png and both paths are printed, with the two images'
# stack fingerprints. With ROTVIZ_UPDATE_GOLDENS=1 in the environment the test copies OUTPUT
# over GOLDEN instead (do that only when a change is meant to change the picture).
#
# The first word of COMMAND may be an executable target, e.g. rotviz::rotviz. A relative
# OUTPUT is taken in the current binary folder, a relative GOLDEN in the current source folder.
# Comes with find_package(rotviz).
set_property(GLOBAL PROPERTY ROTVIZ_IMAGE_TEST_RUNNER
             "${CMAKE_CURRENT_LIST_DIR}/RotvizImageTestRun.cmake")

function(rotviz_add_image_test)
  cmake_parse_arguments(PARSE_ARGV 0 ARG ""
                        "NAME;OUTPUT;GOLDEN;MAX_DIFF_PIXELS;THRESHOLD;WORKING_DIRECTORY" "COMMAND")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rotviz_add_image_test: unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  foreach(required NAME COMMAND OUTPUT GOLDEN)
    if(NOT ARG_${required})
      message(FATAL_ERROR "rotviz_add_image_test: ${required} is required")
    endif()
  endforeach()
  if(NOT DEFINED ARG_MAX_DIFF_PIXELS)
    set(ARG_MAX_DIFF_PIXELS 0)
  endif()
  if(NOT DEFINED ARG_THRESHOLD)
    set(ARG_THRESHOLD 0.1)
  endif()
  if(NOT ARG_MAX_DIFF_PIXELS MATCHES "^[0-9]+$")
    message(FATAL_ERROR "rotviz_add_image_test(${ARG_NAME}): MAX_DIFF_PIXELS must be a whole "
                        "number, got '${ARG_MAX_DIFF_PIXELS}'")
  endif()
  if(NOT ARG_THRESHOLD MATCHES "^(0(\\.[0-9]+)?|1(\\.0*)?|\\.[0-9]+)$")
    message(FATAL_ERROR "rotviz_add_image_test(${ARG_NAME}): THRESHOLD must be within 0..1, "
                        "got '${ARG_THRESHOLD}'")
  endif()
  if(NOT TARGET rotviz::rotviz)
    message(FATAL_ERROR "rotviz_add_image_test: the rotviz::rotviz executable target is missing "
                        "(find_package(rotviz) gives it)")
  endif()
  get_filename_component(output "${ARG_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  get_filename_component(golden "${ARG_GOLDEN}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(workdir "${CMAKE_CURRENT_BINARY_DIR}")
  if(ARG_WORKING_DIRECTORY)
    set(workdir "${ARG_WORKING_DIRECTORY}")
  endif()
  set(command ${ARG_COMMAND})
  list(GET command 0 program)
  if(TARGET "${program}")
    list(REMOVE_AT command 0)
    list(INSERT command 0 "$<TARGET_FILE:${program}>")
  endif()
  # The test's settings go to a generated file (generator expressions evaluated), read by the
  # runner script at test time: no quoting of the command through the command line.
  set(content "set(ROTVIZ_COMMAND")
  foreach(word IN LISTS command)
    string(APPEND content " [==[${word}]==]")
  endforeach()
  string(APPEND content ")\n"
         "set(ROTVIZ_EXECUTABLE [==[$<TARGET_FILE:rotviz::rotviz>]==])\n"
         "set(ROTVIZ_OUTPUT [==[${output}]==])\n"
         "set(ROTVIZ_GOLDEN [==[${golden}]==])\n"
         "set(ROTVIZ_MAX_DIFF_PIXELS ${ARG_MAX_DIFF_PIXELS})\n"
         "set(ROTVIZ_THRESHOLD ${ARG_THRESHOLD})\n")
  set(config "${CMAKE_CURRENT_BINARY_DIR}/rotviz_image_test_${ARG_NAME}_$<CONFIG>.cmake")
  file(GENERATE OUTPUT "${config}" CONTENT "${content}")
  get_property(runner GLOBAL PROPERTY ROTVIZ_IMAGE_TEST_RUNNER)
  add_test(NAME "${ARG_NAME}"
           COMMAND "${CMAKE_COMMAND}" "-DROTVIZ_IMAGE_TEST_CONFIG=${config}" -P "${runner}"
           WORKING_DIRECTORY "${workdir}")
endfunction()
