# rotviz::render — the headless renderer: GL context (OSMesa), RAII GL objects, shaders
# (embedded from shaders/), generated geometry, stb_truetype labels; (figure, options) → image.
# The only library that includes a GL header.
# libOSMesa is opened at run time (dlopen), not linked; the build only checks that it and the
# core-profile header are installed.
find_library(ROTVIZ_OSMESA OSMesa REQUIRED)
find_path(ROTVIZ_GL_INCLUDE GL/glcorearb.h REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/RotvizEmbed.cmake)
add_library(rotviz_render osmesa_context.cpp gl_functions.cpp shader.cpp geometry.cpp text.cpp framing.cpp
            label_layout.cpp plan.cpp readback.cpp draw_list.cpp gpu_mesh.cpp renderer.cpp)
add_library(rotviz::render ALIAS rotviz_render)
set(shaders ${PROJECT_SOURCE_DIR}/shaders)
set(assets ${PROJECT_SOURCE_DIR}/assets)
rotviz_embed(rotviz_render rotviz::render::embedded
  meshVert=${shaders}/mesh.vert meshFrag=${shaders}/mesh.frag
  edgeVert=${shaders}/edge.vert edgeGeom=${shaders}/edge.geom edgeFrag=${shaders}/edge.frag
  textVert=${shaders}/text.vert textFrag=${shaders}/text.frag
  dejavuSans=${assets}/DejaVuSans.ttf dejavuSansOblique=${assets}/DejaVuSans-Oblique.ttf)
set_target_properties(rotviz_render PROPERTIES EXPORT_NAME render OUTPUT_NAME rotviz_render)
target_include_directories(rotviz_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rotviz_render SYSTEM PRIVATE ${ROTVIZ_GL_INCLUDE} ${ROTVIZ_STB_INCLUDE})
target_link_libraries(rotviz_render PUBLIC rotviz::scene rotviz::image
                                    PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_render EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
