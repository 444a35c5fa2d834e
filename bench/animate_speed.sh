#!/usr/bin/env bash
# Whole-process time of a 120-frame 1280x720 4x MSAA animation of the default figure (issue
# "Animations"), median of N runs (default 5), side by side in one run:
#   rotviz animate                     (what does not move drawn once, partial read-back)
#   redraw_everything                  (the same frames redrawn and read back whole, PNG encoding
#                                       pipelined on a second thread: a bare OSMesa loop's work)
#   matplotlib (python3-matplotlib)    bench/peers/animate_matplotlib.py
#   VTK 9 offscreen (python3-vtk9, under xvfb-run from xvfb)   bench/peers/animate_vtk.py
# Peers that are not installed are skipped with the apt-get line that installs them.
# Run after a release build (scripts/demo.sh). Usage: bench/animate_speed.sh [runs] [frames]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="$root/build/release/src/cli/rotviz"
redraw="$root/build/release/bench/redraw_everything"
runs="${1:-5}"
frames="${2:-120}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
time_runs_in() {  # folder command...: each run into an emptied folder
  local folder="$1"
  shift
  for _ in $(seq "$runs"); do
    rm -rf "$folder" && mkdir -p "$folder"
    seconds_of "$@"
  done | median
}
report() {  # name seconds
  printf '%-36s median of %d: %7.3f s\n' "$1" "$runs" "$2"
}

cd "$scratch"
"$rotviz" animate --frames 4 --size 1280x720 -o warm_%d.png --quiet  # page cache, not measured
rotviz_s=$(time_runs_in r "$rotviz" animate --frames "$frames" --size 1280x720 --samples 4 -o r/f_%04d.png --quiet)
report "rotviz animate" "$rotviz_s"
redraw_s=$(time_runs_in e "$redraw" "$frames" 1280x720 e/f_%04d.png)
report "redraw everything (rotviz renderer)" "$redraw_s"
printf '  ratio redraw / rotviz: %.2f\n' "$(echo "$redraw_s / $rotviz_s" | bc -l)"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  mpl_s=$(time_runs_in m /usr/bin/python3 "$root/bench/peers/animate_matplotlib.py" "$frames" m/f_%04d.png)
  report "matplotlib" "$mpl_s"
  printf '  ratio matplotlib / rotviz: %.2f\n' "$(echo "$mpl_s / $rotviz_s" | bc -l)"
else
  echo "matplotlib skipped: apt-get install python3-matplotlib"
fi
if /usr/bin/python3 -c 'import vtk' 2>/dev/null && command -v xvfb-run >/dev/null; then
  vtk_s=$(time_runs_in v xvfb-run -a -s "-screen 0 1280x720x24" /usr/bin/python3 "$root/bench/peers/animate_vtk.py" "$frames" v/f_%04d.png)
  report "VTK offscreen (xvfb-run)" "$vtk_s"
  printf '  ratio VTK / rotviz: %.2f\n' "$(echo "$vtk_s / $rotviz_s" | bc -l)"
else
  echo "VTK skipped: apt-get install python3-vtk9 xvfb"
fi
