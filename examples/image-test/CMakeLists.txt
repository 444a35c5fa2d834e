# A project that tests its own figures against goldens with an installed rotviz:
#   cmake --install <rotviz build> --prefix <prefix>
#   cmake -S examples/image-test -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example && ctest --test-dir build-example
cmake_minimum_required(VERSION 3.22)
project(rotviz_image_test_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(rotviz 0.1 REQUIRED)
enable_testing()

# The figure of a document, rendered by the rotviz executable and compared with its golden.
# 60 of the 76800 pixels may differ (0.08%): another Mesa or CPU moves a few edge pixels.
rotviz_add_image_test(
  NAME quarter_turn
  COMMAND rotviz::rotviz render --axis 0,0,1 --angle 90 --size 320x240 -o quarter_turn.png
  OUTPUT quarter_turn.png
  GOLDEN golden/quarter_turn.png
  MAX_DIFF_PIXELS 60)

# The same comparison through the C++ API (rotviz::image): the report and the diff image.
add_executable(compare_figure compare_figure.cpp)
target_link_libraries(compare_figure PRIVATE rotviz::image)
add_test(NAME api_compare
         COMMAND compare_figure ${CMAKE_CURRENT_SOURCE_DIR}/golden/quarter_turn.png
                 ${CMAKE_CURRENT_BINARY_DIR}/quarter_turn.png
                 ${CMAKE_CURRENT_BINARY_DIR}/api_diff.png)
set_tests_properties(api_compare PROPERTIES DEPENDS quarter_turn)

# A scene file rendered through the library (rotviz::pipeline) by a program of one's own, and
# the same scene through the rotviz executable: the two images are the same, pixel for pixel.
add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE rotviz::pipeline)
set(scene ${CMAKE_CURRENT_SOURCE_DIR}/../scenes/tseng.json)
add_test(NAME api_render_scene COMMAND render_scene ${scene} api_scene.png 480x360)
add_test(NAME cli_render_scene
         COMMAND rotviz::rotviz render --scene ${scene} --size 480x360 -o cli_scene.png)
add_test(NAME api_equals_cli COMMAND rotviz::rotviz diff cli_scene.png api_scene.png)
set_tests_properties(api_equals_cli PROPERTIES DEPENDS "api_render_scene;cli_render_scene")
