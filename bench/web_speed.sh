#!/usr/bin/env bash
# The web page against the PNG, whole process, runs alternating (A B A B ...), median of N
# (default 5): `rotviz render -o fig.html` and `-o fig.png` of the default figure at 1600x1200,
# and the page's time to its figure in headless Chromium (a screenshot of it against one of an
# empty page), with what takes the page's bytes. Run after a release build.
# Usage: bench/web_speed.sh [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="${ROTVIZ:-$root/build/release/src/cli/rotviz}"
runs="${1:-5}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
cd "$scratch"
: >html.times
: >png.times
for _ in $(seq "$runs"); do
  seconds_of "$rotviz" render -o fig.html >>html.times
  seconds_of "$rotviz" render -o fig.png >>png.times
done
html="$(median <html.times)"
png="$(median <png.times)"
printf 'render -o fig.html  %.3f s\nrender -o fig.png   %.3f s\nratio (html/png)    %.2f\n' \
  "$html" "$png" "$(echo "$html / $png" | bc -l)"
"$rotviz" render -o fig.html
printf 'page: %d bytes\n' "$(stat -c %s fig.html)"
# What takes the bytes: each <script> and the <style>.
awk 'BEGIN { RS = "</script>|</style>" } {
  n = split($0, parts, /<script[^>]*id="|<style>/); if (n < 2) next
  id = parts[n]; sub(/".*/, "", id); if ($0 ~ /<style>[^<]*$/) id = "style (KaTeX css, fonts)"
  printf "  %-28s %8d bytes\n", id, length($0) }' fig.html
# The page's time to its figure in headless Chromium: a screenshot of it (taken once the figure is
# drawn) against one of an empty page, whole process, alternating.
if command -v chromium >/dev/null; then
  echo '<!DOCTYPE html><title>empty</title>' >empty.html
  shot() {
    chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
      --user-data-dir="$scratch/profile" --window-size=1600,1300 --virtual-time-budget=20000 \
      --screenshot="$scratch/shot.png" "file://$scratch/$1"
  }
  : >page.times
  : >empty.times
  for _ in $(seq "$runs"); do
    seconds_of shot fig.html >>page.times
    seconds_of shot empty.html >>empty.times
  done
  page="$(median <page.times)"
  empty="$(median <empty.times)"
  printf 'Chromium screenshot: the page %.3f s, an empty page %.3f s: the figure takes %.3f s\n' \
    "$page" "$empty" "$(echo "$page - $empty" | bc -l)"
fi
