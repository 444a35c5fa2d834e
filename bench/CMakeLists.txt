find_package(benchmark REQUIRED)
add_executable(rotation_bench rotation_bench.cpp)
target_link_libraries(rotation_bench PRIVATE rotviz::core benchmark::benchmark rotviz_warnings)
