#!/usr/bin/env bash
# rotviz on a GPU through EGL, side by side with llvmpipe on the same machine (the
# goals: the 120-frame 1280x720 animation in at most 0.6 s on the GPU, an 8K still with 16
# samples in at most 1.5 s). Whole process, median of N runs (default 5), for
#   the default still at 1920x1080,
#   the default still at 7680x4320 with --samples 16,
#   the 120-frame 1280x720 animation of the default figure (4x MSAA),
# each once on the GPU (--backend egl, which takes the first EGL device that is not a software
# one) and once on llvmpipe (--backend osmesa where libOSMesa loads; else EGL on Mesa's
# surfaceless platform with LIBGL_ALWAYS_SOFTWARE=1), with the ratios.
# Run after a release build (scripts/demo.sh). Usage: bench/gpu_speed.sh [runs] [frames]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="${ROTVIZ:-$root/build/release/src/cli/rotviz}"
runs="${1:-5}"
frames="${2:-120}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"
cd "$scratch"

# What each side draws with, as rotviz reports it.
gpu=(env ROTVIZ_BACKEND=egl)
if "$rotviz" render --backend osmesa --size 64x48 -o probe.png 2>/dev/null; then
  cpu=(env ROTVIZ_BACKEND=osmesa)
else
  cpu=(env ROTVIZ_BACKEND=egl ROTVIZ_EGL_DEVICE=surfaceless LIBGL_ALWAYS_SOFTWARE=1)
fi
describe() {  # side...: the --verbose line naming backend, device and renderer
  "$@" "$rotviz" render --verbose --size 64x48 -o probe.png 2>&1 | head -1
}
echo "GPU side: $(describe "${gpu[@]}")"
echo "CPU side: $(describe "${cpu[@]}")"
if describe "${gpu[@]}" | grep -q llvmpipe; then
  echo "gpu_speed: EGL found no GPU here (its renderer is llvmpipe): both sides are software" >&2
fi
echo "cores: $(nproc)"

time_in() {  # folder side... -- command...: median of `runs`, each into an emptied folder
  local folder="$1"
  shift
  for _ in $(seq "$runs"); do
    rm -rf "$folder" && mkdir -p "$folder"
    seconds_of "$@"
  done | median
}
row() {  # name gpu_seconds cpu_seconds
  printf '%-34s GPU %7.3f s   llvmpipe %7.3f s   llvmpipe/GPU %6.2f\n' "$1" "$2" "$3" \
    "$(echo "$3 / $2" | bc -l)"
}

for side in gpu cpu; do  # warm the page cache and the drivers' shader caches, not measured
  declare -n prefix="$side"
  "${prefix[@]}" "$rotviz" render --size 640x480 -o warm.png
  "${prefix[@]}" "$rotviz" animate --frames 4 --size 1280x720 -o "warm_%d.png" --quiet
done

still_gpu=$(time_in s "${gpu[@]}" "$rotviz" render --size 1920x1080 -o s/fig.png)
still_cpu=$(time_in s "${cpu[@]}" "$rotviz" render --size 1920x1080 -o s/fig.png)
row "still 1920x1080" "$still_gpu" "$still_cpu"

big_gpu=$(time_in b "${gpu[@]}" "$rotviz" render --size 7680x4320 --samples 16 -o b/fig.png)
big_cpu=$(time_in b "${cpu[@]}" "$rotviz" render --size 7680x4320 --samples 16 -o b/fig.png)
row "still 7680x4320, 16 samples" "$big_gpu" "$big_cpu"

anim_gpu=$(time_in a "${gpu[@]}" "$rotviz" animate --frames "$frames" --size 1280x720 \
  --samples 4 -o a/f_%04d.png --quiet)
anim_cpu=$(time_in a "${cpu[@]}" "$rotviz" animate --frames "$frames" --size 1280x720 \
  --samples 4 -o a/f_%04d.png --quiet)
row "animation $frames frames 1280x720" "$anim_gpu" "$anim_cpu"

# The same pictures from both sides (the goldens' tolerance, 0.25 %).
"${gpu[@]}" "$rotviz" render --size 1920x1080 -o gpu.png
"${cpu[@]}" "$rotviz" render --size 1920x1080 -o cpu.png
"$rotviz" diff cpu.png gpu.png --max-diff-ratio 0.0025 || echo "gpu_speed: the GPU's still differs from llvmpipe's beyond 0.25 %" >&2
printf 'goals: animation <= 0.6 s (%s), 8K still <= 1.5 s (%s)\n' \
  "$(echo "$anim_gpu <= 0.6" | bc -l | sed 's/1/met/; s/0/missed/')" \
  "$(echo "$big_gpu <= 1.5" | bc -l | sed 's/1/met/; s/0/missed/')"
