# rotviz::pipeline — a scene as it is drawn: a scene file with overrides resolved (panels and
# their inheritance, defaults, the rotation), the figure at any time, panel grids and titles,
# the printed scene and its fingerprint, frame names, output checks, and renderScene, the
# library's entry point. Flags and exit codes stay in the CLI; GL stays in rotviz::render.
rotviz_library(pipeline resolved_scene.cpp print_scene.cpp outputs.cpp panels.cpp
                        frames.cpp
                        render_scene.cpp
                        sequence.cpp video.cpp batch.cpp terminal.cpp comparison.cpp
                        solve_report.cpp latex.cpp watch.cpp still.cpp animate.cpp override_flags.cpp
                        web_figure.cpp)
target_link_libraries(rotviz_pipeline PUBLIC rotviz::render rotviz::scene rotviz::image rotviz::core
                                      PRIVATE nlohmann_json::nlohmann_json
                                              $<BUILD_INTERFACE:rotviz_warnings>)
