find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core (Eigen only).
add_executable(core_tests
  core/orthogonal_test.cpp
  core/identities_test.cpp
  core/properties_test.cpp
  core/euler_test.cpp
  core/reference_cases_test.cpp)
target_link_libraries(core_tests PRIVATE rotviz::core GTest::gtest_main nlohmann_json::nlohmann_json
                                         rotviz_warnings)
target_compile_definitions(core_tests PRIVATE
  ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(core_tests TEST_PREFIX "core." PROPERTIES LABELS "core" DISCOVERY_TIMEOUT 60)

# Rotation specs and value parsing.
add_executable(scene_tests scene/rotation_spec_test.cpp scene/animation_test.cpp
                           scene/mesh_test.cpp scene/scene_file_test.cpp
                           scene/scene_schema_test.cpp scene/markup_test.cpp
                           scene/figure_steps_test.cpp scene/mesh_fit_test.cpp
                           scene/figure_view_test.cpp scene/tex_subset_test.cpp
                           scene/settings_test.cpp scene/setting_fields_test.cpp)
target_link_libraries(scene_tests PRIVATE rotviz::scene GTest::gtest_main
                                          nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(scene_tests PRIVATE ROTVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_tests TEST_PREFIX "scene." PROPERTIES LABELS "scene" DISCOVERY_TIMEOUT 60)
# The project documents itself: README and docs/ never point outside the repository (a clone
# has no design folder beside it).
add_test(NAME docs.self_contained
         COMMAND sh -c "! grep -nE '\\.\\./shared|shared/(MATH|DESIGN|STYLE)' README.md docs/*.md"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.self_contained PROPERTIES LABELS docs)

# The scene schema through a real JSON Schema validator (Debian's python3-jsonschema, which
# scripts/setup.sh installs; Debian's own interpreter, not whichever python3 is first on PATH).
add_test(NAME scene.schema_validates
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scene/check_schema.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(scene.schema_validates PROPERTIES LABELS scene)

# The command line, run as a user runs it.
add_executable(cli_tests cli/solve_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                                        Eigen3::Eigen rotviz_warnings)
target_compile_definitions(cli_tests PRIVATE ROTVIZ_EXE="$<TARGET_FILE:rotviz>"
                                             ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(cli_tests rotviz)
gtest_discover_tests(cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli" DISCOVERY_TIMEOUT 60)

# The renderer on a real GL context: the backend auto chooses (OSMesa where it loads), and
# again on EGL (egl.* tests, ROTVIZ_BACKEND=egl; they never rewrite goldens).
set(egl_environment "ROTVIZ_BACKEND=egl;ROTVIZ_UPDATE_GOLDENS=0")
add_executable(render_tests render/render_test.cpp)
target_link_libraries(render_tests PRIVATE rotviz::render GTest::gtest_main rotviz_warnings)
# render_test reaches the GL contexts' private factory (backends.hpp).
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render/gl)
target_compile_definitions(render_tests PRIVATE
  ROTVIZ_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(render_tests TEST_PREFIX "render." PROPERTIES LABELS "gl" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(render_tests TEST_PREFIX "egl.render." PROPERTIES LABELS "gl-egl"
                     ENVIRONMENT "${egl_environment}" DISCOVERY_TIMEOUT 60)

# Framing, label layout and text, on the layout library alone: it links neither GL nor Cairo.
add_executable(layout_tests render/layout_test.cpp render/text_layout_test.cpp)
target_link_libraries(layout_tests PRIVATE rotviz::render_layout rotviz_render_layout_internal
                                           GTest::gtest_main rotviz_warnings)
gtest_discover_tests(layout_tests TEST_PREFIX "layout." PROPERTIES LABELS "layout"
                     DISCOVERY_TIMEOUT 60)
# The vector backend's parts that need no page: hidden surfaces, the crop, the PDF page groups.
add_executable(vector_unit_tests render/hidden_surface_test.cpp render/occlusion_test.cpp
                                 render/page_crop_test.cpp
                                 render/pdf_page_group_test.cpp
                                 render/recorded_calls_test.cpp)
target_link_libraries(vector_unit_tests PRIVATE rotviz::render_vector GTest::gtest_main
                                                rotviz_warnings)
target_include_directories(vector_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render/vector)
# recorded_calls_test reaches vector_canvas.hpp, which declares the canvas on a Cairo context.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROTVIZ_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(vector_unit_tests PRIVATE PkgConfig::ROTVIZ_TEST_CAIRO)
gtest_discover_tests(vector_unit_tests TEST_PREFIX "vector." PROPERTIES LABELS "vector"
                     DISCOVERY_TIMEOUT 60)

# The pipeline without a context: resolving scenes and overrides, panels, printing, fingerprints,
# frame names, output checks, watching files.
add_executable(pipeline_tests pipeline/resolve_test.cpp pipeline/mesh_objects_test.cpp pipeline/override_flags_test.cpp pipeline/latex_test.cpp
                              pipeline/watch_test.cpp)
target_link_libraries(pipeline_tests PRIVATE rotviz::pipeline GTest::gtest_main
                                             nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(pipeline_tests PRIVATE
  ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(pipeline_tests TEST_PREFIX "pipeline." PROPERTIES LABELS "pipeline"
                     DISCOVERY_TIMEOUT 60)
# And renderScene on a real context.
add_executable(pipeline_gl_tests pipeline/render_scene_test.cpp)
target_link_libraries(pipeline_gl_tests PRIVATE rotviz::pipeline GTest::gtest_main
                                                nlohmann_json::nlohmann_json rotviz_warnings)
gtest_discover_tests(pipeline_gl_tests TEST_PREFIX "pipeline." PROPERTIES LABELS "gl"
                     DISCOVERY_TIMEOUT 60)
# Labels clear of one another, of the arrowheads and of the edges, on the gallery at three
# sizes (once, on the backend auto chooses: the layout does not depend on it).
add_executable(label_tests pipeline/label_collision_test.cpp)
target_link_libraries(label_tests PRIVATE rotviz::pipeline GTest::gtest_main
                                          nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(label_tests PRIVATE
  ROTVIZ_GALLERY_DIR="${PROJECT_SOURCE_DIR}/examples/gallery")
gtest_discover_tests(label_tests TEST_PREFIX "pipeline." PROPERTIES LABELS "gl"
                     DISCOVERY_TIMEOUT 60)
# Contrast of every label and vector against what lies behind it, from the pixels of the
# gallery in each theme (WCAG ratios).
add_executable(contrast_tests pipeline/contrast_test.cpp)
target_link_libraries(contrast_tests PRIVATE rotviz::pipeline GTest::gtest_main rotviz_warnings)
target_compile_definitions(contrast_tests PRIVATE
  ROTVIZ_GALLERY_DIR="${PROJECT_SOURCE_DIR}/examples/gallery")
gtest_discover_tests(contrast_tests TEST_PREFIX "pipeline." PROPERTIES LABELS "gl"
                     DISCOVERY_TIMEOUT 60)
# PDF and SVG figures rasterised by Poppler and librsvg (scripts/setup.sh installs
# poppler-utils and librsvg2-bin) and compared with the PNGs the GL renderer draws.
add_executable(vector_tests pipeline/vector_test.cpp pipeline/vector_latex_test.cpp
                            pipeline/vector_random_test.cpp)
target_link_libraries(vector_tests PRIVATE rotviz::pipeline GTest::gtest_main
                                           nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(vector_tests PRIVATE
  ROTVIZ_GALLERY_DIR="${PROJECT_SOURCE_DIR}/examples/gallery"
  ROTVIZ_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(vector_tests TEST_PREFIX "vector." PROPERTIES LABELS "vector"
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(pipeline_gl_tests TEST_PREFIX "egl.pipeline." PROPERTIES LABELS "gl-egl"
                     ENVIRONMENT "${egl_environment}" DISCOVERY_TIMEOUT 60)

# The web backend: the page's data and the glTF binary in-process (assimp loads it back), and the
# pages in headless Chromium (scripts/setup.sh installs it) against the PNGs. The browser's tests
# run in the release build only: what they add to the in-process ones is Chromium's and the
# viewer's JavaScript, which a sanitizer does not see.
find_package(assimp REQUIRED)
add_executable(web_tests pipeline/web_test.cpp)
target_link_libraries(web_tests PRIVATE rotviz::pipeline assimp::assimp GTest::gtest_main
                                        nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(web_tests PRIVATE
  ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(web_tests TEST_PREFIX "web." PROPERTIES LABELS "web" DISCOVERY_TIMEOUT 60)
if(NOT ROTVIZ_SANITIZE)
  find_program(ROTVIZ_CHROMIUM chromium)
  if(NOT ROTVIZ_CHROMIUM)
    message(FATAL_ERROR "the web pages' tests need Chromium (scripts/setup.sh installs it)")
  endif()
  add_executable(web_browser_tests pipeline/web_browser_test.cpp)
  target_link_libraries(web_browser_tests PRIVATE rotviz::pipeline GTest::gtest_main
                                                  nlohmann_json::nlohmann_json rotviz_warnings)
  target_compile_definitions(web_browser_tests PRIVATE
    ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ROTVIZ_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
    ROTVIZ_CHROMIUM="${ROTVIZ_CHROMIUM}")
  gtest_discover_tests(web_browser_tests TEST_PREFIX "web." PROPERTIES LABELS "web"
                       DISCOVERY_TIMEOUT 60)
endif()

# examples/latex/: a short paper with a .pdf_tex figure, a PNG under a TikZ overlay and a gallery
# figure, built with pdflatex (texlive-latex-base, texlive-pictures; scripts/setup.sh installs
# them) by the rotviz under test, as a user runs it.
add_test(NAME latex.paper_builds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/latex_paper_test.sh $<TARGET_FILE:rotviz>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/latex-paper)
set_tests_properties(latex.paper_builds PROPERTIES LABELS vector)

# Every command of README.md and docs/ run as written, and every LaTeX snippet typeset
# (tests/docs/run_docs.py says what it leaves out and why). In the release build only: its
# figures are full size, and the sanitised build runs the same code in the other suites.
if(NOT ROTVIZ_SANITIZE)
  add_test(NAME docs.commands_run_as_written
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_docs.py
                   $<TARGET_FILE:rotviz> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs-run)
  set_tests_properties(docs.commands_run_as_written PROPERTIES LABELS gl-docs TIMEOUT 900)
  if(ROTVIZ_BUILD_PYTHON)
    set_tests_properties(docs.commands_run_as_written PROPERTIES
                         ENVIRONMENT "ROTVIZ_PYTHON_DIR=${ROTVIZ_PYTHON_DIR}")
  endif()
endif()

# docs/scheduling.md's Slurm job arrays on a Slurm of one node that the test starts on this
# machine (tests/scheduler/slurm_test.py; skipped, saying why, without slurm-wlm and munge or
# root). In the release build only: the sanitised build runs the same sharding in cli_tests.
if(NOT ROTVIZ_SANITIZE)
  add_test(NAME slurm.shards
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scheduler/slurm_test.py
                   $<TARGET_FILE:rotviz> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm-run)
  set_tests_properties(slurm.shards PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1200)
endif()

# The Python package (src/python) under pytest, on Debian's interpreter: each file a test of its
# own, so that they run in parallel, each in a temporary folder of its own. They hold the
# package to the program under test (ROTVIZ_PROGRAM), whose numbers and pixels it must give.
if(ROTVIZ_BUILD_PYTHON)
  set(python_environment "PYTHONPATH=${ROTVIZ_PYTHON_DIR};ROTVIZ_PROGRAM=$<TARGET_FILE:rotviz>")
  set(python_files solve scene diff plugin memory)
  if(ROTVIZ_SANITIZE)
    # The module under AddressSanitizer in an interpreter that is not: ASan's runtime loaded
    # first, with the C++ runtime beside it (ASan finds __cxa_throw only in a library there at
    # its start), and no leak report (the interpreter keeps what it allocates to its end). The
    # process's growth is not measured here (ASan's quarantine holds what is freed).
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment "LD_PRELOAD=${asan_runtime}:${cxx_runtime}"
         "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:intercept_tls_get_addr=0")
    list(REMOVE_ITEM python_files memory)
  endif()
  foreach(file IN LISTS python_files)
    add_test(NAME python.${file}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python-tmp-${file}
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${file}.py)
    set_tests_properties(python.${file} PROPERTIES ENVIRONMENT "${python_environment}"
                         LABELS python TIMEOUT 600)
  endforeach()
  # The figures again through EGL (the only backend where a release has no OSMesa; it lets a
  # context be current on one thread at a time, which the package's threads must respect).
  add_test(NAME egl.python.scene
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python-tmp-egl-scene
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_scene.py)
  set_tests_properties(egl.python.scene PROPERTIES
                       ENVIRONMENT "${python_environment};ROTVIZ_BACKEND=egl"
                       LABELS "python;gl-egl" TIMEOUT 600)
  # examples/notebook.ipynb run headless, as Jupyter runs it (Debian's python3-nbconvert and
  # python3-ipykernel): any error in a cell fails the test.
  if(NOT ROTVIZ_SANITIZE)  # the same package code as the tests above; Jupyter's own is not ours
    add_test(NAME python.notebook
             COMMAND ${Python3_EXECUTABLE} -m nbconvert --to notebook --execute
                     --output-dir ${CMAKE_CURRENT_BINARY_DIR}/python-notebook
                     ${PROJECT_SOURCE_DIR}/examples/notebook.ipynb)
    set_tests_properties(python.notebook PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${ROTVIZ_PYTHON_DIR};PYDEVD_DISABLE_FILE_VALIDATION=1"
                         LABELS python TIMEOUT 300)
  endif()
endif()

# Checks of the tree, not of what it compiles to: the release build runs them, and the sanitised
# build, whose compile commands give the same answers slower, leaves them out.
if(NOT ROTVIZ_SANITIZE)
  # scripts/check-deps.sh (which CI runs on the builds) on two small trees of its own: the
  # project's files reached through relative paths are its own, a header no package owns fails.
  add_test(NAME scripts.check_deps
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_deps_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.check_deps PROPERTIES LABELS docs)

  # The layers of docs/architecture.md, on the includes.
  add_test(NAME layers.includes COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers.sh)
  set_tests_properties(layers.includes PROPERTIES LABELS docs)
  # ...and each breach planted in a copy of src/ is caught: by the check, and by the build where
  # the unit's target cannot reach the header (each unit compiled with its own command).
  add_test(NAME layers.planted_violations
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/layers_test.py
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/compile_commands.json)
  set_tests_properties(layers.planted_violations PROPERTIES LABELS docs)
endif()

# Golden images: `ROTVIZ_UPDATE_GOLDENS=1 ctest --preset release -L golden` rewrites them.
# One label per test, read as a regular expression by ctest: "gl-golden" matches -L gl,
# -L golden and -LE gl alike (a list of labels does not survive gtest_discover_tests).
add_executable(golden_tests render/golden_test.cpp)
target_link_libraries(golden_tests PRIVATE rotviz::render GTest::gtest_main rotviz_warnings)
target_compile_definitions(golden_tests PRIVATE
  ROTVIZ_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ROTVIZ_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(golden_tests TEST_PREFIX "golden." PROPERTIES LABELS "gl-golden"
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(golden_tests TEST_PREFIX "egl.golden." PROPERTIES LABELS "gl-golden-egl"
                     ENVIRONMENT "${egl_environment}" DISCOVERY_TIMEOUT 60)

add_executable(render_cli_tests cli/render_cli_test.cpp cli/animate_cli_test.cpp
                                cli/bad_inputs_test.cpp cli/scene_cli_test.cpp)
target_link_libraries(render_cli_tests PRIVATE rotviz::image GTest::gtest_main
                                               nlohmann_json::nlohmann_json Eigen3::Eigen
                                               rotviz_warnings)
target_compile_definitions(render_cli_tests PRIVATE ROTVIZ_EXE="$<TARGET_FILE:rotviz>"
                           ROTVIZ_BAD_INPUTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad-inputs"
                           ROTVIZ_GALLERY_DIR="${PROJECT_SOURCE_DIR}/examples/gallery")
add_dependencies(render_cli_tests rotviz)
gtest_discover_tests(render_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "gl-cli"
                     DISCOVERY_TIMEOUT 60)

add_executable(image_tests image/png_test.cpp image/diff_test.cpp image/pixelmatch_test.cpp)
target_link_libraries(image_tests PRIVATE rotviz::image GTest::gtest_main rotviz_warnings)
target_include_directories(image_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/image)
target_compile_definitions(image_tests PRIVATE ROTVIZ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               ROTVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(image_tests TEST_PREFIX "image." PROPERTIES LABELS "image" DISCOVERY_TIMEOUT 60)
# The PNG reader under valgrind's memcheck (stb_image once read a palette it never
# wrote, which ASan cannot see): the PNG tests, the fuzz corpus among them. Not in sanitizer
# builds, whose runtime valgrind cannot host.
find_program(ROTVIZ_VALGRIND valgrind)
if(ROTVIZ_VALGRIND AND NOT ROTVIZ_SANITIZE)
  add_test(NAME image.png_under_valgrind
           COMMAND ${ROTVIZ_VALGRIND} -q --error-exitcode=9 $<TARGET_FILE:image_tests>
                   --gtest_filter=Png*)
  set_tests_properties(image.png_under_valgrind PROPERTIES LABELS image TIMEOUT 300)
endif()

add_executable(diff_cli_tests cli/diff_cli_test.cpp)
target_link_libraries(diff_cli_tests PRIVATE rotviz::image GTest::gtest_main
                                             nlohmann_json::nlohmann_json rotviz_warnings)
target_compile_definitions(diff_cli_tests PRIVATE ROTVIZ_EXE="$<TARGET_FILE:rotviz>")
add_dependencies(diff_cli_tests rotviz)
gtest_discover_tests(diff_cli_tests TEST_PREFIX "cli." PROPERTIES LABELS "cli" DISCOVERY_TIMEOUT 60)

# rotviz_add_image_test, the CMake function users get with find_package(rotviz): the CLI's
# default figure against the renderer's golden (0.25% of 480x360 = 432 pixels, as the
# renderer's goldens), and a figure of another rotation, which must fail.
rotviz_add_image_test(NAME golden.cli_default
                      COMMAND rotviz::rotviz render --size 480x360 -o cli_default.png
                      OUTPUT output/cli_default.png GOLDEN golden/default.png
                      MAX_DIFF_PIXELS 432 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
rotviz_add_image_test(NAME golden.cli_wrong_golden_fails
                      COMMAND rotviz::rotviz render --size 480x360 --axis 1,2,3 --angle 140
                              --improper -o cli_wrong.png
                      OUTPUT output/cli_wrong.png GOLDEN golden/default.png
                      MAX_DIFF_PIXELS 432 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
rotviz_add_image_test(NAME egl.golden.cli_default
                      COMMAND rotviz::rotviz render --size 480x360 --backend egl -o cli_default_egl.png
                      OUTPUT output/cli_default_egl.png GOLDEN golden/default.png
                      MAX_DIFF_PIXELS 432 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
set_tests_properties(golden.cli_default golden.cli_wrong_golden_fails PROPERTIES LABELS gl-golden)
set_tests_properties(egl.golden.cli_default PROPERTIES LABELS gl-golden-egl
                     ENVIRONMENT "${egl_environment}")
# It must fail for the right reason: the comparison, with the diff image's path printed; and it
# must never rewrite the golden it is compared with (ROTVIZ_UPDATE_GOLDENS=1 ctest once copied
# this wrong figure over golden/default.png).
set_tests_properties(golden.cli_wrong_golden_fails PROPERTIES
                     PASS_REGULAR_EXPRESSION "diff: +[^ ]*cli_wrong.png.diff.png"
                     ENVIRONMENT "ROTVIZ_UPDATE_GOLDENS=0")

# The example project, built against the installed package (not under sanitizers: the installed
# libraries would carry them into a project that does not link their runtimes).
if(NOT ROTVIZ_SANITIZE)
  add_test(NAME install.example_project
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/example_test.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.example_project PROPERTIES LABELS gl-install TIMEOUT 300)
endif()

# The gallery (examples/gallery/): every scene rendered at 480x360 — an animation's middle
# frame — and compared with its golden through rotviz_add_image_test, at the renderer goldens'
# tolerance (0.25% = 432 pixels).
file(GLOB gallery_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/gallery/*.json)
# Each scene twice: on the backend auto chooses (gallery.*) and on EGL (egl.gallery.*).
foreach(backend auto egl)
  if(backend STREQUAL "auto")
    set(prefix "")
    set(folder gallery)
    set(backend_flag "")  # ROTVIZ_BACKEND, if set, still chooses
  else()
    set(prefix "${backend}.")
    set(folder gallery-${backend})
    set(backend_flag --backend ${backend})
  endif()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output/${folder})
  foreach(scene IN LISTS gallery_scenes)
    get_filename_component(name ${scene} NAME_WE)
    if(name MATCHES "^animation_")
      rotviz_add_image_test(NAME ${prefix}gallery.${name}
                            COMMAND rotviz::rotviz animate --scene ${scene} --size 480x360
                                    --range 15:16 --quiet ${backend_flag} -o ${name}_%d.png
                            OUTPUT output/${folder}/${name}_15.png
                            GOLDEN golden/gallery/${name}.png MAX_DIFF_PIXELS 432
                            WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output/${folder})
    else()
      rotviz_add_image_test(NAME ${prefix}gallery.${name}
                            COMMAND rotviz::rotviz render --scene ${scene} --size 480x360
                                    ${backend_flag} -o ${name}.png
                            OUTPUT output/${folder}/${name}.png GOLDEN golden/gallery/${name}.png
                            MAX_DIFF_PIXELS 432
                            WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output/${folder})
    endif()
    if(backend STREQUAL "auto")
      set_tests_properties(gallery.${name} PROPERTIES LABELS gl-golden)
    else()
      set_tests_properties(${prefix}gallery.${name} PROPERTIES LABELS gl-golden-egl
                           ENVIRONMENT "${egl_environment}")
    endif()
  endforeach()
endforeach()
