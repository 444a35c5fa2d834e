# rotviz::core — the algebra of orthogonal transformations. Eigen only: no GL, no I/O.
add_library(rotviz_core orthogonal.cpp euler.cpp)
add_library(rotviz::core ALIAS rotviz_core)
set_target_properties(rotviz_core PROPERTIES EXPORT_NAME core OUTPUT_NAME rotviz_core)
# rotviz/core/version.hpp, from the project's version.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/rotviz/core/version.hpp @ONLY)
target_include_directories(rotviz_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rotviz_core PUBLIC rotviz::base Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_core EXPORT rotvizTargets)
install(DIRECTORY include/ ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
