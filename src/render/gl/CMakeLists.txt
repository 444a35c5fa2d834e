# rotviz::render_gl — the GL backend: the context (OSMesa or EGL, opened at run time with
# dlopen, not linked: building needs only the core-profile header of libgl-dev and EGL's
# headers of libegl-dev), RAII GL objects, the shaders (embedded from shaders/), the frame
# passes, the read-back and the Renderer: (figure, options) → image. The only library that
# includes a GL header.
find_path(ROTVIZ_GL_INCLUDE GL/glcorearb.h REQUIRED)
find_path(ROTVIZ_EGL_INCLUDE EGL/egl.h REQUIRED)
rotviz_library(render_gl context.cpp osmesa_context.cpp egl_context.cpp gl_functions.cpp
                         dynamic_library.cpp shader.cpp readback.cpp gpu_mesh.cpp renderer.cpp gl_state.cpp
                         frame_passes.cpp)
set(shaders ${PROJECT_SOURCE_DIR}/shaders)
rotviz_embed(rotviz_render_gl rotviz::render::embedded
  meshVert=${shaders}/mesh.vert meshFrag=${shaders}/mesh.frag
  edgeVert=${shaders}/edge.vert edgeGeom=${shaders}/edge.geom edgeFrag=${shaders}/edge.frag
  textVert=${shaders}/text.vert textFrag=${shaders}/text.frag)
target_include_directories(rotviz_render_gl SYSTEM PRIVATE ${ROTVIZ_GL_INCLUDE}
                                                           ${ROTVIZ_EGL_INCLUDE})
target_link_libraries(rotviz_render_gl PUBLIC rotviz::render_layout
                                       PRIVATE ${CMAKE_DL_LIBS}
                                               $<BUILD_INTERFACE:rotviz_render_layout_internal>
                                               $<BUILD_INTERFACE:rotviz_warnings>)
