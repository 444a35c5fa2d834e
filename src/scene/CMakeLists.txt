# rotviz::scene — what is drawn: rotation specs (flags, --rotation strings), and later the
# figure model, scene files and meshes. Depends on the core only (and, later, assimp).
add_library(rotviz_scene values.cpp rotation_spec.cpp)
add_library(rotviz::scene ALIAS rotviz_scene)
set_target_properties(rotviz_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME rotviz_scene)
target_include_directories(rotviz_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rotviz_scene PUBLIC rotviz::core PRIVATE $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_scene EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
