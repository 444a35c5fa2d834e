# The Python package rotviz (docs/python.md): the pybind11 module rotviz._rotviz on
# rotviz::pipeline, and the package's Python beside it (rotviz/: the API, the module's type stubs and the
# pytest plugin rotviz.testing). Built into ${ROTVIZ_PYTHON_DIR}/rotviz, where
# `PYTHONPATH=${ROTVIZ_PYTHON_DIR}` imports it; installed under ROTVIZ_PYTHON_INSTALL_DIR.
find_package(pybind11 2.6 CONFIG REQUIRED)

set(ROTVIZ_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the built package lies")
# No LTO: the libraries are not built with it (and clang-tidy reads the same flags).
pybind11_add_module(rotviz_python NO_EXTRAS module.cpp)
set_target_properties(rotviz_python PROPERTIES OUTPUT_NAME _rotviz
                                             LIBRARY_OUTPUT_DIRECTORY ${ROTVIZ_PYTHON_DIR}/rotviz)
target_link_libraries(rotviz_python PRIVATE rotviz::pipeline rotviz_warnings)

# The package's own files, copied beside the module whenever they change.
set(package_files __init__.py _rotviz.pyi testing.py py.typed)
set(copied)
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${ROTVIZ_PYTHON_DIR}/rotviz/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/rotviz/${file}
                             ${ROTVIZ_PYTHON_DIR}/rotviz/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rotviz/${file})
  list(APPEND copied ${ROTVIZ_PYTHON_DIR}/rotviz/${file})
endforeach()
# pytest finds the plugin rotviz.testing by its entry point (pytest11) in the package's metadata.
configure_file(entry_points.txt.in ${ROTVIZ_PYTHON_DIR}/rotviz-${PROJECT_VERSION}.dist-info/entry_points.txt @ONLY)
configure_file(METADATA.in ${ROTVIZ_PYTHON_DIR}/rotviz-${PROJECT_VERSION}.dist-info/METADATA @ONLY)
add_custom_target(rotviz_python_files ALL DEPENDS ${copied})
add_dependencies(rotviz_python rotviz_python_files)

set(ROTVIZ_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where the Python package is installed, under the prefix (Debian's dist-packages)")
install(TARGETS rotviz_python LIBRARY DESTINATION ${ROTVIZ_PYTHON_INSTALL_DIR}/rotviz COMPONENT python)
list(TRANSFORM package_files PREPEND rotviz/)
install(FILES ${package_files} DESTINATION ${ROTVIZ_PYTHON_INSTALL_DIR}/rotviz COMPONENT python)
install(DIRECTORY ${ROTVIZ_PYTHON_DIR}/rotviz-${PROJECT_VERSION}.dist-info
        DESTINATION ${ROTVIZ_PYTHON_INSTALL_DIR} COMPONENT python)
