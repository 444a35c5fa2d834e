#!/usr/bin/env bash
# Whole-process time of one frame out of a long sequence: what a shard pays for planning
# (issue "Untrusted scenes", item 7; goal: --frames 100000 --range 0:1 under 2 s), median of N
# runs (default 5), for a fixed camera and for an orbit, at 1,000, 10,000 and 100,000 frames.
# The framing is fitted to at most 1024 sample frames; what grows with --frames is the pass over
# every frame's label texts. Run after a release build. Usage: bench/plan_speed.sh [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="$root/build/release/src/cli/rotviz"
runs="${1:-5}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"

"$rotviz" animate --frames 4 -o warm_%d.png --quiet  # page cache, not measured
for frames in 1000 10000 100000; do
  fixed=$(time_runs "$rotviz" animate --frames "$frames" --range 0:1 -o f_%06d.png --quiet)
  orbit=$(time_runs "$rotviz" animate --frames "$frames" --range 0:1 --orbit 360 -o o_%06d.png --quiet)
  printf '%6d frames, --range 0:1   fixed camera %6.3f s   orbit %6.3f s   (median of %d)\n' \
    "$frames" "$fixed" "$orbit" "$runs"
done
