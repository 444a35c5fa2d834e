# rotviz_library(NAME source...): one of rotviz's libraries, the target rotviz_NAME (the file
# librotviz_NAME), with its alias rotviz::NAME and the exported name NAME; its public headers in
# the folder's include/, installed beside it. What it links and any other include folder are
# the caller's.
function(rotviz_library name)
  add_library(rotviz_${name} ${ARGN})
  add_library(rotviz::${name} ALIAS rotviz_${name})
  set_target_properties(rotviz_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rotviz_${name})
  target_include_directories(rotviz_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS rotviz_${name} EXPORT rotvizTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
