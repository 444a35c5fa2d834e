# A figures-only project: no compiler (LANGUAGES NONE), only the rotviz executable and
# rotviz_add_image_test (find_package(rotviz) failed here, in assimp's package
# config). Configured, built and tested by ../example_test.sh against an installed rotviz;
# ROTVIZ_EXAMPLE_GOLDEN is examples/image-test's golden of the same figure.
cmake_minimum_required(VERSION 3.22)
project(rotviz_figures_only LANGUAGES NONE)
find_package(rotviz 0.1 REQUIRED)
enable_testing()
rotviz_add_image_test(
  NAME quarter_turn
  COMMAND rotviz::rotviz render --axis 0,0,1 --angle 90 --size 320x240 -o quarter_turn.png
  OUTPUT quarter_turn.png
  GOLDEN ${ROTVIZ_EXAMPLE_GOLDEN}
  MAX_DIFF_PIXELS 60)
