#!/usr/bin/env bash
# Whole-process time of the default figure as a vector PDF, median of N runs (default 5), side
# by side with its PNG at 1600x1200 and with the same figure drawn by hand in TikZ with
# tikz-3dplot (bench/peers/tikz_default_figure.tex, through pdflatex) when pdflatex and
# tikz-3dplot are installed (texlive-latex-base, texlive-pictures). Also the PDF's size and
# whether it embeds a raster (pdfimages). Run after a release build.
# Usage: bench/pdf_vs_peers.sh [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="${ROTVIZ:-$root/build/release/src/cli/rotviz}"
runs="${1:-5}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"

cd "$scratch"
"$rotviz" render -o warm.pdf  # page cache, not measured
pdf_s=$(time_runs "$rotviz" render -o fig.pdf)
png_s=$(time_runs "$rotviz" render --size 1600x1200 -o fig.png)
printf 'rotviz render -o fig.pdf            median of %d: %.3f s (%d bytes' "$runs" "$pdf_s" \
  "$(stat -c %s fig.pdf)"
if command -v pdfimages >/dev/null; then
  printf ', %d embedded images' "$(pdfimages -list fig.pdf | tail -n +3 | wc -l)"
fi
printf ')\n'
printf 'rotviz render 1600x1200 -o fig.png  median of %d: %.3f s\n' "$runs" "$png_s"

if command -v pdflatex >/dev/null && kpsewhich tikz-3dplot.sty >/dev/null 2>&1; then
  cp "$root/bench/peers/tikz_default_figure.tex" .
  pdflatex -interaction=batchmode -halt-on-error tikz_default_figure.tex >/dev/null  # warm
  tikz_s=$(time_runs pdflatex -interaction=batchmode -halt-on-error tikz_default_figure.tex)
  printf 'TikZ + tikz-3dplot through pdflatex  median of %d: %.3f s\n' "$runs" "$tikz_s"
  printf 'rotviz PDF / TikZ: %.2f\n' "$(echo "$pdf_s / $tikz_s" | bc -l)"
else
  echo "pdflatex with tikz-3dplot not installed: no TikZ peer (apt-get install texlive-pictures)"
fi
