# rotviz::core — the algebra of orthogonal transformations. Eigen only: no GL, no I/O.
rotviz_library(core orthogonal.cpp euler.cpp)
# rotviz/core/version.hpp, from the project's version.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/rotviz/core/version.hpp @ONLY)
target_include_directories(rotviz_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(rotviz_core PUBLIC rotviz::base Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:rotviz_warnings>)
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
