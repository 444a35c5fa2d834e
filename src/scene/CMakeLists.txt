# rotviz::scene — what is drawn: rotation specs (flags, --rotation strings), the figure model
# and the default rotation figure, meshes loaded with assimp into plain CPU data. Only this
# library sees assimp.
find_package(assimp REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/RotvizEmbed.cmake)
rotviz_library(scene values.cpp options.cpp rotation_spec.cpp mesh.cpp mesh_import.cpp figure_parts.cpp rotation_figure.cpp
                     animation.cpp settings.cpp scene_file.cpp scene_values_reader.cpp scene_objects.cpp
                     markup.cpp tex_subset.cpp json_writer.cpp setting_fields.cpp)
rotviz_embed(rotviz_scene rotviz::embedded wedgeObj=${PROJECT_SOURCE_DIR}/assets/wedge.obj)
target_link_libraries(rotviz_scene PUBLIC rotviz::core PRIVATE assimp::assimp
                                                               nlohmann_json::nlohmann_json
                                                               $<BUILD_INTERFACE:rotviz_warnings>)
