#!/usr/bin/env bash
# rotviz diff against the reference tool, pixelmatch (npm), on pairs of rendered figures that
# differ by a degree of rotation, a colour, the size of the labels, or anti-aliasing only:
# the differing-pixel counts must be equal on every pair (exit 1 if not): rotviz diff follows
# pixelmatch 7.2.0, the version its docs cite, whose checkerboard makes bg-clear differ.
# Then the speed on a 1920x1080 pair, whole process, median of 5, beside pixelmatch's CLI and
# ImageMagick's `compare -metric AE` when it is installed. Needs node/npm (the npm registry) and
# a release build (scripts/demo.sh). Usage: bench/diff_vs_pixelmatch.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="$root/build/release/src/cli/rotviz"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
npm init -y >/dev/null 2>&1
npm install --silent pixelmatch@7.2.0 >/dev/null 2>&1
pixelmatch="node $scratch/node_modules/.bin/pixelmatch"

vi=0.57735026918962573,-0.57735026918962573,0.57735026918962573
render() { "$rotviz" render --size 640x480 "$@"; }
render -o base.png
render -o improper.png --axis 1,2,3 --angle 140 --improper
# name: arguments of the variant (compared with base.png, or with improper.png for imp-*)
declare -A variants=(
  [deg+0.5]="--axis 1,1,0 --angle 125.7643897deg --vector $vi"
  [deg+1]="--axis 1,1,0 --angle 126.2643897deg --vector $vi"
  [deg-1]="--axis 1,1,0 --angle 124.2643897deg --vector $vi"
  [deg+2]="--axis 1,1,0 --angle 127.2643897deg --vector $vi"
  [axis-tilt]="--axis 1,1,0.02 --angle 125.2643897deg --vector $vi"
  [view+1]="--view -119,25"
  [view-3]="--view -123,25"
  [elev+2]="--view -120,27"
  [bg-grey]="--background #f2f2f2"
  [bg-cream]="--background #fffaf0"
  [bg-clear]="--background transparent"
  [font-1.05]="--font-scale 1.05"
  [font-1.1]="--font-scale 1.1"
  [font-0.9]="--font-scale 0.9"
  [aa-1]="--samples 1"
  [aa-16]="--samples 16"
  [aa-9]="--samples 9"
  [no-labels]="--no-labels"
  [no-mesh]="--no-mesh"
  [ortho]="--ortho"
  [imp-deg+1]="--axis 1,2,3 --angle 141 --improper"
  [imp-aa-1]="--axis 1,2,3 --angle 140 --improper --samples 1"
  [imp-font-1.1]="--axis 1,2,3 --angle 140 --improper --font-scale 1.1"
)
fail=0
printf '%-14s %10s %10s %8s\n' pair rotviz pixelmatch off
for name in $(printf '%s\n' "${!variants[@]}" | sort); do
  # shellcheck disable=SC2086
  render -o "$name.png" ${variants[$name]}
  reference=base.png
  [[ $name == imp-* ]] && reference=improper.png
  ours=$("$rotviz" diff "$reference" "$name.png" --json | sed -E 's/.*"diff_pixels": ([0-9]+).*/\1/') || true
  theirs=$($pixelmatch "$reference" "$name.png" "diff-$name.png" 0.1 | sed -nE 's/different pixels: ([0-9]+)/\1/p') || true  # exits non-zero when different
  off=$(awk -v a="$ours" -v b="$theirs" 'BEGIN { d = a - b; if (d < 0) d = -d; printf "%.2f%%", b ? 100 * d / b : (d ? 100 : 0) }')
  ok=$([ -n "$ours" ] && [ "$ours" = "$theirs" ] && echo 1 || echo 0)
  printf '%-14s %10s %10s %8s\n' "$name" "$ours" "$theirs" "$off"
  [ "$ok" = 1 ] || fail=1
done

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
time5() {
  local runs=5
  time_runs "$@"
}
"$rotviz" render --size 1920x1080 -o A.png
"$rotviz" render --size 1920x1080 --view -118,25 -o B.png
echo
printf 'speed, 1920x1080 pair, whole process, median of 5:\n'
printf '  rotviz diff             %.3f s\n' "$(time5 "$rotviz" diff A.png B.png)"
printf '  rotviz diff --diff-out  %.3f s\n' "$(time5 "$rotviz" diff A.png B.png --diff-out d1.png)"
printf '  pixelmatch CLI (writes its diff image)  %.3f s\n' "$(time5 $pixelmatch A.png B.png d2.png 0.1)"
if command -v compare >/dev/null && compare -version 2>/dev/null | grep -q ImageMagick; then
  printf '  ImageMagick compare -metric AE        %.3f s\n' "$(time5 compare -metric AE A.png B.png d3.png)"
else
  echo "  ImageMagick not installed (apt-get install imagemagick): skipped"
fi
exit "$fail"
