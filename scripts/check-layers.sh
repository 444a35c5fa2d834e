#!/usr/bin/env bash
# The layers of docs/architecture.md, checked on the includes: each folder of src/ includes only
# what its layer may (core: Eigen and the standard library; image: nothing of the project; scene:
# core; render: core, scene, image, and GL only in the units that draw; pipeline: the libraries'
# public headers, no GL and no CLI; cli: everything). Prints
# each include that breaks a rule and exits 1 if any does. Usage: scripts/check-layers.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root/src"
status=0
# folder, then an extended regex of the includes it must not have.
check() {
  local files="$1" forbidden="$2" why="$3"
  local hits
  # shellcheck disable=SC2086
  hits=$(grep -HnE "^#include [<\"]($forbidden)" $files 2>/dev/null || true)
  if [[ -n "$hits" ]]; then
    echo "$hits" | sed "s|\$|   <- $why|"
    status=1
  fi
}
project='rotviz/(core|image|scene|render)/'
check "$(find core -name '*.[ch]pp')" "rotviz/(image|scene|render|pipeline)/|GL/|EGL/|assimp/|nlohmann/|stb/|CLI/" \
  "core includes only Eigen and the standard library"
check "$(find image -name '*.[ch]pp')" "rotviz/(core|scene|render|pipeline)/|GL/|EGL/|assimp/|CLI/" \
  "image depends on nothing else of the project"
check "$(find scene -name '*.[ch]pp')" "rotviz/(image|render|pipeline)/|GL/|EGL/|gl\.hpp|CLI/" \
  "scene includes core only, and no GL"
check "$(find render -name '*.[ch]pp')" "rotviz/pipeline/|CLI/|[a-z_]+_command\.hpp|figure_flags\.hpp" \
  "render never includes the CLI"
check "$(find pipeline -name '*.[ch]pp')" \
  "CLI/|GL/|EGL/|[a-z_]+_command\.hpp|figure_flags\.hpp|(gl|gl_objects|shader|text|geometry)\.hpp" \
  "pipeline sees the libraries' public headers only: no GL, no CLI"
# The units that decide where things go are GL-free (testable without a context).
check "$(ls render/{framing,label_layout,plan,draw_list,readback,hidden_surface,vector_visibility,svg_text,page_crop,pdf_page_group}.[ch]pp)" \
  "gl\.hpp|gl_objects\.hpp|shader\.hpp|GL/|EGL/|rotviz/render/context\.hpp|cairo" \
  "framing, label layout, planning, draw lists, read-back arithmetic, hiding, visibility, the SVG text layer, the crop and the PDF page groups are GL-free"
# The vector backend draws with Cairo only: no GL, no context.
check "render/vector_figure.cpp" \
  "gl\.hpp|gl_objects\.hpp|shader\.hpp|GL/|EGL/|rotviz/render/context\.hpp" \
  "the vector backend needs no GL context"
unset project
exit "$status"
