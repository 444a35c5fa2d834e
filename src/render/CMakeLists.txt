# rotviz::render — the renderer, in three libraries whose folders the build keeps apart
# (docs/architecture.md):
#   layout/  rotviz::render_layout  what goes where, GL-free and Cairo-free: framing, label
#            layout, the plan, the draw list, text metrics, generated geometry, and the types
#            the backends share (rotviz/render/layout.hpp);
#   gl/      rotviz::render_gl      the GL backend: contexts (OSMesa, EGL), GL objects, shaders,
#            the frame passes, the read-back, the Renderer;
#   vector/  rotviz::render_vector  the vector backend: Cairo pages (PDF, SVG), hidden surfaces;
#   web/     rotviz::render_web     the web backend: the HTML page (three.js, KaTeX) and glTF.
# A unit includes another folder's private header only where its target puts that folder on
# its include path: gl and vector see layout's private headers, layout sees neither of theirs,
# and only gl has the GL and EGL headers' folders, only vector Cairo's.
include(${PROJECT_SOURCE_DIR}/cmake/RotvizEmbed.cmake)

# Layout's private headers, for the two backends only (not installed, not for the pipeline).
add_library(rotviz_render_layout_internal INTERFACE)
target_include_directories(rotviz_render_layout_internal INTERFACE
                           ${CMAKE_CURRENT_SOURCE_DIR}/layout)

add_subdirectory(layout)
add_subdirectory(gl)
add_subdirectory(vector)
add_subdirectory(web)

# All three, as one target: what the pipeline, the CLI and users' projects link.
add_library(rotviz_render INTERFACE)
add_library(rotviz::render ALIAS rotviz_render)
set_target_properties(rotviz_render PROPERTIES EXPORT_NAME render)
target_link_libraries(rotviz_render INTERFACE rotviz::render_layout rotviz::render_gl
                                              rotviz::render_vector rotviz::render_web)
install(TARGETS rotviz_render EXPORT rotvizTargets)
