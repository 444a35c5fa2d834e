#!/bin/sh
# Builds paper.pdf from paper.tex and its three figures, each as a paper's author makes them:
#   fig-default.pdf + .pdf_tex   the default figure, its labels typeset by LaTeX (--latex)
#   fig-improper.png + .tikz     an improper rotation as a PNG, its labels a TikZ overlay
#   fig-gallery.pdf              a gallery scene (Dubeau 6.3.1) as a vector PDF, labels in it
# Usage: examples/latex/build.sh [ROTVIZ] [OUT]  (default: rotviz on PATH, build/latex-paper)
# Needs pdflatex and TikZ (Debian: texlive-latex-base, texlive-pictures).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
rotviz=${1:-rotviz}
out=${2:-build/latex-paper}
case $rotviz in */*) rotviz=$(cd "$(dirname "$rotviz")" && pwd)/$(basename "$rotviz") ;; esac
mkdir -p "$out"
cd "$out"
"$rotviz" render --width 3.3in -o fig-default.pdf --latex
"$rotviz" render --scene "$here/../scenes/improper_dark.json" --theme document \
  --width 3.3in --dpi 300 -o fig-improper.png --overlay fig-improper.tikz
"$rotviz" render --scene "$here/../gallery/dubeau_6_3_1.json" --width 6.9in -o fig-gallery.pdf
cp "$here/paper.tex" .
# Twice, as LaTeX wants for its references; a failure shows the log's errors.
for pass in 1 2; do
  if ! pdflatex -interaction=nonstopmode -halt-on-error paper.tex > pdflatex.out 2>&1; then
    grep -A3 '^!' paper.log >&2 || tail -20 pdflatex.out >&2
    exit 1
  fi
done
echo "$out/paper.pdf"
