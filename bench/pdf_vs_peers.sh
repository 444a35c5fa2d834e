#!/usr/bin/env bash
# Whole-process time of the default figure as a vector PDF, median of N runs (default 5), side
# by side with its PNG at 1600x1200 and with the same figure drawn by hand in TikZ with
# tikz-3dplot (bench/peers/tikz_default_figure.tex, through pdflatex) when pdflatex and
# tikz-3dplot are installed (texlive-latex-base, texlive-pictures), and in Asymptote's three
# module (bench/peers/asy_default_figure.asy, its vector mode -render=0) when asy is installed
# (Debian: asymptote). Also each PDF's size, whether it embeds a raster (pdfimages) and whether
# its labels are text (pdffonts). Run after a release build.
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
if command -v pdffonts >/dev/null; then
  printf ', %d fonts' "$(pdffonts fig.pdf | tail -n +3 | wc -l)"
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

if command -v asy >/dev/null; then
  cp "$root/bench/peers/asy_default_figure.asy" .
  asy -f pdf -render=0 -o asy_vector asy_default_figure.asy >/dev/null 2>&1  # warm
  asy_s=$(time_runs asy -f pdf -render=0 -o asy_vector asy_default_figure.asy)
  printf 'Asymptote three, vector (-render=0)   median of %d: %.3f s (%d bytes, %d fonts)\n' \
    "$runs" "$asy_s" "$(stat -c %s asy_vector.pdf)" "$(pdffonts asy_vector.pdf | tail -n +3 | wc -l)"
  printf 'rotviz PDF / Asymptote vector: %.2f\n' "$(echo "$pdf_s / $asy_s" | bc -l)"
  # Its raster mode needs an X display: headless it writes nothing.
  rm -f asy_raster.pdf
  asy -f pdf -render=4 -o asy_raster asy_default_figure.asy >/dev/null 2>&1 && asy_rc=0 || asy_rc=$?
  if [ -s asy_raster.pdf ]; then
    printf 'Asymptote three, raster (-render=4): %.3f s\n' \
      "$(time_runs asy -f pdf -render=4 -o asy_raster asy_default_figure.asy)"
  else
    printf 'Asymptote three, raster (-render=4): exit %d, no file written (no display)\n' "$asy_rc"
  fi
else
  echo "asy not installed: no Asymptote peer (apt-get install asymptote)"
fi
