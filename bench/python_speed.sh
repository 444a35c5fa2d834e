#!/usr/bin/env bash
# The Python package against the program and against matplotlib, whole process, each case's runs
# alternating (A B C A B C ...), median of N (default 5): `import rotviz` (and a bare
# interpreter), the default figure to a PNG at 1600x1200 and to a PDF from Python
# (rotviz.Scene().save), from the program (rotviz render -o), and from matplotlib's mplot3d
# (bench/peers/still_matplotlib.py, when python3-matplotlib is installed), with the ratios.
# Run after a release build. Usage: bench/python_speed.sh [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="${ROTVIZ:-$root/build/release/src/cli/rotviz}"
export PYTHONPATH="${ROTVIZ_PYTHON_DIR:-$root/build/release/python}"
runs="${1:-5}"
python=/usr/bin/python3
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
cd "$scratch"
"$python" -c 'import rotviz' || { echo "python_speed: no rotviz package under $PYTHONPATH" >&2; exit 2; }
matplotlib=0
if "$python" -c 'import matplotlib' 2>/dev/null; then
  matplotlib=1
fi

# Each case's commands, run in turn `runs` times; prints each one's median.
interleaved() {  # label command... (commands separated by ::)
  local commands=() current=() label
  for arg in "$@"; do
    if [ "$arg" = "::" ]; then commands+=("${current[*]}"); current=(); else current+=("$arg"); fi
  done
  commands+=("${current[*]}")
  local i
  for i in "${!commands[@]}"; do : >"times.$i"; done
  for _ in $(seq "$runs"); do
    for i in "${!commands[@]}"; do
      seconds_of bash -c "${commands[$i]}" >>"times.$i"
    done
  done
  for i in "${!commands[@]}"; do median <"times.$i"; done
}

"$rotviz" render -o warm.png  # page cache and shader cache, not measured
read -r bare imported < <(interleaved "$python -c pass" :: "$python -c 'import rotviz'" | paste -sd' ')
inside=$("$python" -c 'import time; t = time.perf_counter(); import rotviz; print(time.perf_counter() - t)')
printf 'interpreter alone %.3f s, with import rotviz %.3f s (the import itself, in process: %.3f s)\n' \
  "$bare" "$imported" "$inside"

for format in png pdf; do
  cases=("$python -c \"import rotviz; rotviz.Scene().save('py.$format')\"" ::
         "$rotviz render -o cli.$format")
  if [ "$matplotlib" -eq 1 ]; then
    cases+=(:: "$python $root/bench/peers/still_matplotlib.py mpl.$format")
  fi
  mapfile -t times < <(interleaved "${cases[@]}")
  printf '%s, default figure: Python %.3f s, rotviz render %.3f s (Python / CLI %.2f)' \
    "$format" "${times[0]}" "${times[1]}" "$(echo "${times[0]} / ${times[1]}" | bc -l)"
  if [ "$matplotlib" -eq 1 ]; then
    printf ', matplotlib %.3f s (Python / matplotlib %.2f)' "${times[2]}" \
      "$(echo "${times[0]} / ${times[2]}" | bc -l)"
  fi
  printf '  [median of %d, interleaved]\n' "$runs"
done
