#!/usr/bin/env bash
# 100 figures at 1280x720: one `rotviz batch` process against 100 separate `rotviz render`
# runs, whole process, median of N runs (default 5) of each. Run after a release build.
# Usage: bench/batch_speed.sh [runs] [figures]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="$root/build/release/src/cli/rotviz"
runs="${1:-5}"
figures="${2:-100}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
for i in $(seq 0 $((figures - 1))); do
  printf '{"scene": {"rotation": {"axis": [1, 2, 3], "angle": %d}, "image": {"size": [1280, 720]}}, "output": "b%d.png"}\n' $((10 + 3 * i)) "$i"
done > list.jsonl
"$rotviz" render --size 1280x720 -o warm.png  # page cache, not measured
batch_s=$(for _ in $(seq "$runs"); do
  start=$(date +%s.%N); "$rotviz" batch --quiet list.jsonl; end=$(date +%s.%N)
  echo "$end - $start" | bc -l
done | median)
separate_s=$(for _ in $(seq "$runs"); do
  start=$(date +%s.%N)
  for i in $(seq 0 $((figures - 1))); do
    "$rotviz" render --axis 1,2,3 --angle $((10 + 3 * i)) --size 1280x720 -o "s$i.png"
  done
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
done | median)
printf 'rotviz batch, %d figures          median of %d: %7.3f s\n' "$figures" "$runs" "$batch_s"
printf '%d separate rotviz render runs  median of %d: %7.3f s\n' "$figures" "$runs" "$separate_s"
printf 'ratio separate / batch: %.2f\n' "$(echo "$separate_s / $batch_s" | bc -l)"
