#!/bin/sh
# examples/latex/ built as its README says, with the rotviz under test: the paper's pages must
# rasterise, and its text must hold the labels that LaTeX typeset (the .pdf_tex and the TikZ
# overlay) and those the vector PDF carries.
# Usage: latex_paper_test.sh ROTVIZ SOURCE_DIR OUT
set -eu
rotviz=$1
source=$2
out=$3
rm -rf "$out"
"$source/examples/latex/build.sh" "$rotviz" "$out" > /dev/null
pages=$(pdfinfo "$out/paper.pdf" | sed -n 's/^Pages: *//p')
[ "$pages" -ge 2 ] || { echo "paper.pdf has $pages pages, expected 2 or more" >&2; exit 1; }
pdftoppm -r 40 -png "$out/paper.pdf" "$out/page"
rasterised=$(ls "$out"/page-*.png | wc -l)
[ "$rasterised" -eq "$pages" ] || { echo "$rasterised of $pages pages rasterised" >&2; exit 1; }
text=$(pdftotext "$out/paper.pdf" -)
for label in "θ = 125.26" "θ = 140" "T2 then T1" "θ = 120°"; do
  case $text in
    *"$label"*) ;;
    *) echo "paper.pdf's text lacks \"$label\"" >&2; exit 1 ;;
  esac
done
# Round angles without decimals (LaTeX's degree sign comes out as one character or another).
case $text in
  *"θ = 140.00"*) echo "paper.pdf's text has \"θ = 140.00\": a round angle with decimals" >&2; exit 1 ;;
esac
# The labels of the two LaTeX figures are LaTeX's, in its fonts, not the figures' DejaVu.
fonts=$(pdffonts "$out/paper.pdf")
case $fonts in *CMMI*) ;; *) echo "no Computer Modern math italic in paper.pdf" >&2; exit 1 ;; esac
echo "paper.pdf: $pages pages, labels found"
