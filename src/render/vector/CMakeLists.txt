# rotviz::render_vector — the vector backend: PDF and SVG pages through Cairo, the labels'
# glyphs through FreeType, hidden surfaces resolved on the CPU (no GL context).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROTVIZ_CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft freetype2)
rotviz_library(render_vector hidden_surface.cpp page_crop.cpp pdf_page_group.cpp
                             vector_figure.cpp vector_polygons.cpp vector_raster.cpp
                             svg_text.cpp vector_canvas.cpp vector_visibility.cpp)
target_link_libraries(rotviz_render_vector PUBLIC rotviz::render_layout
                                           PRIVATE PkgConfig::ROTVIZ_CAIRO
                                                   $<BUILD_INTERFACE:rotviz_render_layout_internal>
                                                   $<BUILD_INTERFACE:rotviz_warnings>)
