# rotviz::render_layout — where everything of a figure goes in an image, before and without any
# drawing: the camera's framing, the label layout, a sequence's plan, the draw list both
# backends draw, the labels' text (stb_truetype metrics and glyphs, the embedded DejaVu fonts)
# and the generated geometry. Links neither GL nor Cairo.
rotviz_library(render_layout framing.cpp label_layout.cpp plan.cpp draw_list.cpp text.cpp
                             geometry.cpp)
set(assets ${PROJECT_SOURCE_DIR}/assets)
rotviz_embed(rotviz_render_layout rotviz::render::embedded
  dejavuSans=${assets}/DejaVuSans.ttf dejavuSansOblique=${assets}/DejaVuSans-Oblique.ttf
  dejavuSansBold=${assets}/DejaVuSans-Bold.ttf)
target_include_directories(rotviz_render_layout SYSTEM PRIVATE ${ROTVIZ_STB_INCLUDE})
target_link_libraries(rotviz_render_layout PUBLIC rotviz::scene rotviz::image
                                           PRIVATE $<BUILD_INTERFACE:rotviz_warnings>)
