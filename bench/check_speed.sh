#!/usr/bin/env bash
# rotviz against the bare OSMesa program, side by side in one run: the 120-frame sequence at
# 1280x720 (4x MSAA, PNG) and the 1920x1080 still, whole process, runs alternating between the
# two (A B A B ...), median of N (default 5) each, with each one's peak memory (the median of
# its maximum resident set sizes). The bare program is the fixed yardstick: a loss in rotviz
# shows as a worse ratio. Its build is given by path (any build of it: the team's comes from
# its own build.sh, outside this repository).
# Usage: bench/check_speed.sh BARE [runs] [ROTVIZ]
#   BARE: the bare program's executable; ROTVIZ: default build/release/src/cli/rotviz.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bare="$(realpath "${1:?usage: bench/check_speed.sh BARE [runs] [ROTVIZ]}")"
runs="${2:-5}"
rotviz="$(realpath "${3:-$root/build/release/src/cli/rotviz}")"
[ -x "$bare" ] || { echo "check_speed: $bare: not an executable" >&2; exit 2; }
[ -x "$rotviz" ] || { echo "check_speed: $rotviz: not an executable (build it first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "check_speed: needs GNU time (apt-get install time)" >&2; exit 2; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
mkdir -p seq frames

# One run of a case: "SECONDS KIB" (its output and status ignored).
measure() {  # case who
  local start end
  start=$(date +%s.%N)
  case "$1:$2" in
    sequence:bare) env KEEP_HEAP=1 /usr/bin/time -f '%M' -o rss \
      "$bare" seq 1280 720 120 seq libpng_l1_none 1 4 >/dev/null 2>&1 || true ;;
    sequence:rotviz) /usr/bin/time -f '%M' -o rss \
      "$rotviz" animate --frames 120 --size 1280x720 -o frames/f_%04d.png --quiet \
      >/dev/null 2>&1 || true ;;
    still:bare) /usr/bin/time -f '%M' -o rss \
      "$bare" still 1920 1080 still-bare.png libpng_default >/dev/null 2>&1 || true ;;
    still:rotviz) /usr/bin/time -f '%M' -o rss \
      "$rotviz" render --size 1920x1080 -o still.png >/dev/null 2>&1 || true ;;
  esac
  end=$(date +%s.%N)
  echo "$(echo "$end - $start" | bc -l) $(tail -n 1 rss)"
}
measure still bare >/dev/null  # page cache, not measured
measure still rotviz >/dev/null
[ -s still-bare.png ] || { echo "check_speed: $bare did not write its still" >&2; exit 1; }
[ -s still.png ] || { echo "check_speed: $rotviz did not write its still" >&2; exit 1; }
printf '%-9s %10s %10s %7s %11s %11s\n' case bare rotviz ratio 'bare peak' 'rotviz peak'
for c in sequence still; do
  : >bare.txt
  : >rotviz.txt
  for _ in $(seq "$runs"); do
    measure "$c" bare >>bare.txt
    measure "$c" rotviz >>rotviz.txt
  done
  b=$(cut -d' ' -f1 bare.txt | median)
  r=$(cut -d' ' -f1 rotviz.txt | median)
  bm=$(cut -d' ' -f2 bare.txt | median)
  rm_=$(cut -d' ' -f2 rotviz.txt | median)
  printf '%-9s %8.3f s %8.3f s %7.3f %7.0f MiB %7.0f MiB\n' "$c" "$b" "$r" \
    "$(echo "$r / $b" | bc -l)" "$(echo "$bm / 1024" | bc -l)" "$(echo "$rm_ / 1024" | bc -l)"
done
