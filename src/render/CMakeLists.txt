# rotviz::render — the headless renderer: GL context (OSMesa or EGL), RAII GL objects, shaders
# (embedded from shaders/), generated geometry, stb_truetype labels; (figure, options) → image.
# The only library that includes a GL header.
# libOSMesa and libEGL are opened at run time (dlopen), not linked, and neither is needed to
# build: only the core-profile header (libgl-dev) and EGL's headers (libegl-dev) are.
find_path(ROTVIZ_GL_INCLUDE GL/glcorearb.h REQUIRED)
find_path(ROTVIZ_EGL_INCLUDE EGL/egl.h REQUIRED)
# Vector output (PDF, SVG) through Cairo, its labels in the embedded fonts through FreeType.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROTVIZ_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft freetype2)
include(${PROJECT_SOURCE_DIR}/cmake/RotvizEmbed.cmake)
add_library(rotviz_render context.cpp osmesa_context.cpp egl_context.cpp gl_functions.cpp shader.cpp geometry.cpp text.cpp framing.cpp
            label_layout.cpp plan.cpp readback.cpp draw_list.cpp gpu_mesh.cpp renderer.cpp gl_state.cpp frame_passes.cpp
            hidden_surface.cpp page_crop.cpp pdf_page_group.cpp vector_figure.cpp vector_polygons.cpp vector_raster.cpp svg_text.cpp vector_canvas.cpp
            vector_visibility.cpp)
add_library(rotviz::render ALIAS rotviz_render)
set(shaders ${PROJECT_SOURCE_DIR}/shaders)
set(assets ${PROJECT_SOURCE_DIR}/assets)
rotviz_embed(rotviz_render rotviz::render::embedded
  meshVert=${shaders}/mesh.vert meshFrag=${shaders}/mesh.frag
  edgeVert=${shaders}/edge.vert edgeGeom=${shaders}/edge.geom edgeFrag=${shaders}/edge.frag
  textVert=${shaders}/text.vert textFrag=${shaders}/text.frag
  dejavuSans=${assets}/DejaVuSans.ttf dejavuSansOblique=${assets}/DejaVuSans-Oblique.ttf
  dejavuSansBold=${assets}/DejaVuSans-Bold.ttf)
set_target_properties(rotviz_render PROPERTIES EXPORT_NAME render OUTPUT_NAME rotviz_render)
target_include_directories(rotviz_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rotviz_render SYSTEM PRIVATE ${ROTVIZ_GL_INCLUDE} ${ROTVIZ_EGL_INCLUDE}
                                                  ${ROTVIZ_STB_INCLUDE})
target_link_libraries(rotviz_render PUBLIC rotviz::scene rotviz::image
                                    PRIVATE ${CMAKE_DL_LIBS} PkgConfig::ROTVIZ_CAIRO
                                            $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_render EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
