# Debian packages of rotviz, made by CPack's DEB generator from the install components
# (scripts/package.sh runs it; docs/packages.md says what each holds):
#   rotviz         the program                      (component program)
#   librotviz-dev  the libraries, headers, CMake package and rotviz_add_image_test (dev)
#   python3-rotviz the Python package               (component python)
# Each one's run-time dependencies are dpkg-shlibdeps' (from the ELF files it holds) and, for the
# program and the Python package, what rotviz opens with dlopen: OSMesa, or EGL with Mesa's
# drivers where the release has no OSMesa (ROTVIZ_PACKAGE_GL_DEPENDS, which package.sh sets
# from the release's archive).

set(ROTVIZ_PACKAGE_GL_DEPENDS "libegl1, libegl-mesa0, libgl1-mesa-dri" CACHE STRING
    "what the program and the Python package depend on to draw (opened with dlopen)")
set(ROTVIZ_PACKAGE_REVISION "1" CACHE STRING "the Debian revision of the packages' version")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotviz)
set(CPACK_PACKAGE_VENDOR "the rotviz authors")
set(CPACK_PACKAGE_CONTACT "rotviz maintainers <maintainers@users.noreply.rotviz.example>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL program dev python)
if(NOT ROTVIZ_BUILD_PYTHON)
  set(CPACK_COMPONENTS_ALL program dev)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE ${ROTVIZ_PACKAGE_REVISION})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS OFF)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "")

set(CPACK_DEBIAN_PROGRAM_PACKAGE_NAME rotviz)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_DEPENDS "${ROTVIZ_PACKAGE_GL_DEPENDS}")
set(CPACK_COMPONENT_PROGRAM_DESCRIPTION
    "pictures of 3D rotations, exact numbers and figures
 rotviz draws the figure of an orthogonal transformation of R^3, proper or
 improper: the vectors before and after, the axis, the swept angle and the
 wedge whose diagonal is the vector, with labels. It renders headless (OSMesa
 or EGL, no display) to PNG files and sequences, and through Cairo to vector
 PDF and SVG pages with exact hiding and real text, and to interactive web
 pages (three.js, KaTeX) and glTF; it prints the rotation's
 decomposition (Rodrigues' formula, axis and angle, quaternion, Euler angles)
 and compares images for golden tests.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME librotviz-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# The exported targets name the program (rotviz::rotviz); the libraries' own dependencies are
# what a project that links them compiles against (rotvizConfig.cmake looks for each).
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "rotviz (= ${PROJECT_VERSION}-${ROTVIZ_PACKAGE_REVISION}), cmake (>= 3.22), libeigen3-dev, libassimp-dev, nlohmann-json3-dev, libtinygltf-dev, libcairo2-dev, libfreetype-dev, libdeflate-dev, libstb-dev, pkgconf | pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "pictures of 3D rotations: libraries and headers
 The static libraries of rotviz (the rotation core, scene files, images, the
 renderer's layout, GL, vector and web backends, and the pipeline), their
 headers, the CMake package (find_package(rotviz)) and rotviz_add_image_test(),
 which adds golden-image tests of rotviz's figures to a project's CTest suite.")

if(ROTVIZ_BUILD_PYTHON)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-rotviz)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  # The module is built for this interpreter's ABI (its file name says which).
  set(python_next "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
  math(EXPR python_minor_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${python_next}~), python3 (<< ${Python3_VERSION_MAJOR}.${python_minor_next}), python3-numpy, ${ROTVIZ_PACKAGE_GL_DEPENDS}")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-pytest, python3-ipykernel")
  # Byte-compiled at install and removed at removal, as dh_python3's packages are.
  set(CPACK_DEBIAN_PYTHON_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/cmake/debian/python/postinst
                                                ${PROJECT_SOURCE_DIR}/cmake/debian/python/prerm)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_CONTROL_STRICT_PERMISSION ON)
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
      "pictures of 3D rotations: the Python module
 import rotviz gives rotviz's numbers and figures in scripts and notebooks:
 rotviz.solve (the decomposition of a rotation), rotviz.Scene (a figure as
 PNG, PDF or SVG bytes or a numpy array, shown inline in Jupyter, and its
 animation's frames) and rotviz.diff (image comparison). rotviz.testing is a
 pytest plugin for image tests against golden PNGs.")
endif()

# Each package's copyright and changelog, as Debian policy asks (/usr/share/doc/PACKAGE).
set(doc_packages rotviz librotviz-dev)
set(doc_components program dev)
if(ROTVIZ_BUILD_PYTHON)
  list(APPEND doc_packages python3-rotviz)
  list(APPEND doc_components python)
endif()
set(changelog ${CMAKE_BINARY_DIR}/packaging/changelog.Debian.gz)
add_custom_command(OUTPUT ${changelog}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/packaging
                   COMMAND sh -c "gzip -9n < \"$1\" > \"$2\"" sh
                           ${PROJECT_SOURCE_DIR}/cmake/debian/changelog ${changelog}
                   DEPENDS ${PROJECT_SOURCE_DIR}/cmake/debian/changelog VERBATIM)
add_custom_target(rotviz_package_docs ALL DEPENDS ${changelog})
foreach(package component IN ZIP_LISTS doc_packages doc_components)
  install(FILES ${PROJECT_SOURCE_DIR}/cmake/debian/copyright
          DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${package} COMPONENT ${component}
          EXCLUDE_FROM_ALL)
  install(FILES ${changelog} DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/${package}
          COMPONENT ${component} EXCLUDE_FROM_ALL)
endforeach()

include(CPack)
