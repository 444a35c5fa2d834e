find_package(benchmark REQUIRED)
add_executable(rotation_bench rotation_bench.cpp)
target_link_libraries(rotation_bench PRIVATE rotviz::core benchmark::benchmark rotviz_warnings)
add_executable(png_bench png_bench.cpp)
target_link_libraries(png_bench PRIVATE rotviz::image benchmark::benchmark rotviz_warnings)
target_compile_definitions(png_bench PRIVATE
  ROTVIZ_DEFAULT_BENCH_PNG="${PROJECT_SOURCE_DIR}/tests/golden/default.png")
add_executable(redraw_everything redraw_everything.cpp)
target_link_libraries(redraw_everything PRIVATE rotviz::render rotviz::scene rotviz::image
                                                rotviz_warnings)
add_executable(hiding_bench hiding_bench.cpp)
target_link_libraries(hiding_bench PRIVATE rotviz::render_vector benchmark::benchmark
                                           rotviz_warnings)
target_include_directories(hiding_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/render/vector)
