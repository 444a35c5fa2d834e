# rotviz::render_gl — the GL backend: the context (OSMesa or EGL, opened at run time with
# dlopen, not linked: building needs only the core-profile header of libgl-dev and EGL's
# headers of libegl-dev), RAII GL objects, the shaders (embedded from shaders/), the frame
# passes, the read-back and the Renderer: (figure, options) → image. The only library that
# includes a GL header.
find_path(ROTVIZ_GL_INCLUDE GL/glcorearb.h REQUIRED)
find_path(ROTVIZ_EGL_INCLUDE EGL/egl.h REQUIRED)
add_library(rotviz_render_gl context.cpp osmesa_context.cpp egl_context.cpp gl_functions.cpp
                             dynamic_library.cpp shader.cpp readback.cpp gpu_mesh.cpp renderer.cpp gl_state.cpp
                             frame_passes.cpp)
add_library(rotviz::render_gl ALIAS rotviz_render_gl)
set(shaders ${PROJECT_SOURCE_DIR}/shaders)
rotviz_embed(rotviz_render_gl rotviz::render::embedded
  meshVert=${shaders}/mesh.vert meshFrag=${shaders}/mesh.frag
  edgeVert=${shaders}/edge.vert edgeGeom=${shaders}/edge.geom edgeFrag=${shaders}/edge.frag
  textVert=${shaders}/text.vert textFrag=${shaders}/text.frag)
set_target_properties(rotviz_render_gl PROPERTIES EXPORT_NAME render_gl
                                                  OUTPUT_NAME rotviz_render_gl)
target_include_directories(rotviz_render_gl PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rotviz_render_gl SYSTEM PRIVATE ${ROTVIZ_GL_INCLUDE}
                                                           ${ROTVIZ_EGL_INCLUDE})
target_link_libraries(rotviz_render_gl PUBLIC rotviz::render_layout
                                       PRIVATE ${CMAKE_DL_LIBS}
                                               $<BUILD_INTERFACE:rotviz_render_layout_internal>
                                               $<BUILD_INTERFACE:rotviz_warnings>)
install(TARGETS rotviz_render_gl EXPORT rotvizTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
