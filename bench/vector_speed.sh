#!/usr/bin/env bash
# Vector pages, whole process, median of N runs (default 5): the default PDF, a composition, a
# mesh figure (assimp's Wuson model, about 3,700 faces, when Debian's assimp-testmodels is
# installed), then n crossing discs (through one point, seeded random normals) and n seeded
# random vectors beside the default figure, for n from 25 to 800, and n crossing triangles in one
# OBJ mesh, so that the exact hiding's growth can be read off. With two builds (BEFORE AFTER),
# their runs alternate and the ratio after/before is printed. A figure refused at the hiding's
# budget prints "refused" (exit 2 and one line, as the budget says) instead of its time.
# Usage: bench/vector_speed.sh [BEFORE/rotviz] AFTER/rotviz [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ "$#" -ge 2 ] && [ -x "$2" ]; then
  before="$(realpath "$1")"
  after="$(realpath "$2")"
  runs="${3:-5}"
else
  before=""
  after="$(realpath "${1:-$root/build/release/src/cli/rotviz}")"
  runs="${2:-5}"
fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"

# The scenes, seeded (Python's random, so that every run draws the same ones).
/usr/bin/python3 - <<'EOF'
import json, math, random

def direction(r):
    while True:
        v = [r.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if 0.1 < n <= 1:
            return [round(c / n, 6) for c in v]

for n in (25, 50, 100, 200, 400, 800):
    r = random.Random(n)
    discs = [{"type": "disc", "normal": direction(r), "size": 1.0} for _ in range(n)]
    json.dump({"objects": discs}, open(f"discs_{n}.json", "w"))
    vectors = [{"type": "vector", "to": direction(r)} for _ in range(n)]
    json.dump({"objects": vectors}, open(f"vectors_{n}.json", "w"))
    with open(f"triangles_{n}.obj", "w") as obj:
        for k in range(n):
            for _ in range(3):
                obj.write("v %.6f %.6f %.6f\n" % tuple(r.uniform(-1, 1) for _ in range(3)))
            obj.write("f %d %d %d\n" % (3 * k + 1, 3 * k + 2, 3 * k + 3))
EOF

cases=(default composition)
wuson=/usr/share/assimp/models/OFF/Wuson.off
[ -f "$wuson" ] && cases+=(wuson)
for n in 25 50 100 200 400 800; do
  cases+=("discs_$n" "vectors_$n" "triangles_$n")
done

run_case() {  # case binary: its exit status
  case "$1" in
    default) "$2" render -o fig.pdf ;;
    composition) "$2" render --rotation 'axis=1,0,0;angle=90' --rotation 'axis=0,0,1;angle=60' \
      -o fig.pdf ;;
    wuson) "$2" render --mesh "$wuson" -o fig.pdf ;;
    triangles_*) "$2" render --mesh "$1.obj" -o fig.pdf ;;
    *) "$2" render --scene "$1.json" -o fig.pdf ;;
  esac
}
refused() {  # case binary: "refused" (or "failed: ...") when it does not draw, else nothing
  if ! run_case "$1" "$2" >/dev/null 2>err.txt; then
    if grep -q "budget" err.txt; then echo refused; else echo "failed: $(head -c 200 err.txt)"; fi
  fi
}
"$after" render -o warm.pdf  # page cache, not measured
if [ -n "$before" ]; then
  printf '%-14s %10s %10s %8s\n' case before after ratio
else
  printf '%-14s %10s\n' case seconds
fi
number() { [[ "$1" =~ ^[0-9.]+$ ]]; }
for c in "${cases[@]}"; do
  a=$(refused "$c" "$after")
  b=""
  [ -n "$before" ] && b=$(refused "$c" "$before")
  a_times=()
  b_times=()
  for _ in $(seq "$runs"); do
    if [ -n "$before" ] && [ -z "$b" ]; then
      b_times+=("$(seconds_of run_case "$c" "$before")")
    fi
    if [ -z "$a" ]; then
      a_times+=("$(seconds_of run_case "$c" "$after")")
    fi
  done
  [ -z "$a" ] && a=$(printf '%s\n' "${a_times[@]}" | median)
  if [ -n "$before" ]; then
    [ -z "$b" ] && b=$(printf '%s\n' "${b_times[@]}" | median)
    if number "$a" && number "$b"; then
      printf '%-14s %10.3f %10.3f %8.3f\n' "$c" "$b" "$a" "$(echo "$a / $b" | bc -l)"
    else
      printf '%-14s %10s %10s\n' "$c" "$b" "$a"
    fi
  elif number "$a"; then
    printf '%-14s %10.3f\n' "$c" "$a"
  else
    printf '%-14s %10s\n' "$c" "$a"
  fi
done
