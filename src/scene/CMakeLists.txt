# rotviz::scene — what is drawn: rotation specs (flags, --rotation strings), the figure model
# and the default rotation figure, meshes loaded with assimp into plain CPU data. Only this
# library sees assimp.
find_package(assimp REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/RotvizEmbed.cmake)
add_library(rotviz_scene values.cpp options.cpp rotation_spec.cpp mesh.cpp mesh_import.cpp figure_parts.cpp rotation_figure.cpp
                         animation.cpp settings.cpp scene_file.cpp scene_values_reader.cpp scene_objects.cpp
                         markup.cpp tex_subset.cpp)
add_library(rotviz::scene ALIAS rotviz_scene)
rotviz_embed(rotviz_scene rotviz::embedded wedgeObj=${PROJECT_SOURCE_DIR}/assets/wedge.obj)
set_target_properties(rotviz_scene PROPERTIES EXPORT_NAME scene OUTPUT_NAME rotviz_scene)
target_include_directories(rotviz_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rotviz_scene PUBLIC rotviz::core PRIVATE assimp::assimp
                                                               nlohmann_json::nlohmann_json
                                                               $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_scene EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
