#!/usr/bin/env bash
# Two builds of rotviz side by side in one run, for a change's before and after: the default
# still at 1600x1200, the 120-frame animation at 1280x720 and a batch of 100 figures at
# 1280x720, whole process, runs alternating between the builds, median of N (default 5) each.
# Usage: bench/compare_builds.sh BEFORE/rotviz AFTER/rotviz [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
before="$(realpath "${1:?usage: bench/compare_builds.sh BEFORE/rotviz AFTER/rotviz [runs]}")"
after="$(realpath "${2:?usage: bench/compare_builds.sh BEFORE/rotviz AFTER/rotviz [runs]}")"
runs="${3:-5}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
for i in $(seq 0 99); do
  printf '{"scene": {"rotation": {"axis": [1, 2, 3], "angle": %d}, "image": {"size": [1280, 720]}}, "output": "b%d.png"}\n' $((10 + 3 * i)) "$i"
done > list.jsonl
"$before" render -o warm.png && "$after" render -o warm.png  # page cache, not measured
mkdir -p frames
cases=(still animation batch)
run_case() {  # case binary
  case "$1" in
    still) "$2" render -o still.png ;;
    animation) "$2" animate --frames 120 --size 1280x720 -o frames/f_%04d.png --quiet ;;
    batch) "$2" batch --quiet list.jsonl ;;
  esac
}
printf '%-10s %12s %12s %8s\n' case before after ratio
for c in "${cases[@]}"; do
  b_times=()
  a_times=()
  for _ in $(seq "$runs"); do
    b_times+=("$(seconds_of run_case "$c" "$before")")
    a_times+=("$(seconds_of run_case "$c" "$after")")
  done
  b=$(printf '%s\n' "${b_times[@]}" | median)
  a=$(printf '%s\n' "${a_times[@]}" | median)
  printf '%-10s %10.3f s %10.3f s %8.3f\n' "$c" "$b" "$a" "$(echo "$a / $b" | bc -l)"
done
