# rotviz::base — what every library shares: Result<T> and its Error, ROTVIZ_TRY, ROTVIZ_CHECK;
# base64, XML-escaped and JSON-quoted text for the files that carry them.
# Headers only, the standard library only.
add_library(rotviz_base INTERFACE)
add_library(rotviz::base ALIAS rotviz_base)
set_target_properties(rotviz_base PROPERTIES EXPORT_NAME base)
target_include_directories(rotviz_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS rotviz_base EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
