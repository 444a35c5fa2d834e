# rotviz::render_web — the web backend: an HTML page with the figure, its labels and its motion
# (three.js and KaTeX inside it), and glTF binaries (tinygltf). Links neither GL nor Cairo.
#
# three.js and KaTeX are Debian's (libjs-three r111, libjs-katex, fonts-katex: scripts/setup.sh
# installs them), compressed here with gzip and embedded; nothing of them is in the repository.
find_file(ROTVIZ_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(ROTVIZ_KATEX_JS katex.min.js PATHS /usr/share/javascript/katex NO_DEFAULT_PATH)
find_file(ROTVIZ_KATEX_CSS katex.min.css PATHS /usr/share/javascript/katex NO_DEFAULT_PATH)
find_path(ROTVIZ_KATEX_FONTS KaTeX_Main-Regular.woff2 PATHS /usr/share/fonts/truetype/katex
          NO_DEFAULT_PATH)
find_file(ROTVIZ_THREE_COPYRIGHT copyright PATHS /usr/share/doc/libjs-three NO_DEFAULT_PATH)
find_file(ROTVIZ_KATEX_COPYRIGHT copyright PATHS /usr/share/doc/libjs-katex NO_DEFAULT_PATH)
foreach(found ROTVIZ_THREE_JS ROTVIZ_KATEX_JS ROTVIZ_KATEX_CSS ROTVIZ_KATEX_FONTS
              ROTVIZ_THREE_COPYRIGHT ROTVIZ_KATEX_COPYRIGHT)
  if(NOT ${found})
    message(FATAL_ERROR "${found}: the HTML page needs Debian's libjs-three, libjs-katex and "
                        "fonts-katex (scripts/setup.sh installs them)")
  endif()
endforeach()
find_program(ROTVIZ_GZIP gzip REQUIRED)
find_package(TinyGLTF REQUIRED)

set(packed ${CMAKE_CURRENT_BINARY_DIR}/packed)
file(MAKE_DIRECTORY ${packed})
foreach(pair "three=${ROTVIZ_THREE_JS}" "katex=${ROTVIZ_KATEX_JS}")
  string(REPLACE "=" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  add_custom_command(OUTPUT ${packed}/${name}.js.gz
                     COMMAND ${ROTVIZ_GZIP} -9 -n -c ${file} > ${packed}/${name}.js.gz
                     DEPENDS ${file} VERBATIM)
  list(APPEND packed_files ${packed}/${name}.js.gz)
endforeach()
add_custom_target(rotviz_render_web_packed DEPENDS ${packed_files})

rotviz_library(render_web page_data.cpp html_page.cpp glb.cpp)
add_dependencies(rotviz_render_web rotviz_render_web_packed)
set(fonts ${ROTVIZ_KATEX_FONTS})
rotviz_embed(rotviz_render_web rotviz::render::web_embedded
  viewerJs=${CMAKE_CURRENT_SOURCE_DIR}/viewer.js viewerCss=${CMAKE_CURRENT_SOURCE_DIR}/viewer.css
  threeGz=${packed}/three.js.gz katexGz=${packed}/katex.js.gz katexCss=${ROTVIZ_KATEX_CSS}
  threeCopyright=${ROTVIZ_THREE_COPYRIGHT} katexCopyright=${ROTVIZ_KATEX_COPYRIGHT}
  mainRegular=${fonts}/KaTeX_Main-Regular.woff2 mainBold=${fonts}/KaTeX_Main-Bold.woff2
  mainItalic=${fonts}/KaTeX_Main-Italic.woff2 mathItalic=${fonts}/KaTeX_Math-Italic.woff2
  mathBoldItalic=${fonts}/KaTeX_Math-BoldItalic.woff2 size1Regular=${fonts}/KaTeX_Size1-Regular.woff2
  size2Regular=${fonts}/KaTeX_Size2-Regular.woff2 amsRegular=${fonts}/KaTeX_AMS-Regular.woff2)
target_link_libraries(rotviz_render_web PUBLIC rotviz::render_layout
                                        PRIVATE TinyGLTF::TinyGLTF
                                                $<BUILD_INTERFACE:rotviz_render_layout_internal>
                                                $<BUILD_INTERFACE:rotviz_warnings>)
