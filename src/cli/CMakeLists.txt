# The rotviz executable: subcommands parse, call a library, map errors to exit codes.
add_executable(rotviz main.cpp command.cpp rotation_options.cpp figure_flags.cpp environment.cpp solve_command.cpp render_command.cpp
                      animate_command.cpp batch_command.cpp diff_command.cpp)
target_link_libraries(rotviz PRIVATE rotviz::core rotviz::scene rotviz::render rotviz::image rotviz::pipeline CLI11::CLI11
                                     nlohmann_json::nlohmann_json rotviz_warnings)
add_executable(rotviz::rotviz ALIAS rotviz)
install(TARGETS rotviz EXPORT rotvizTargets COMPONENT program)
