#!/usr/bin/env bash
# Whole-process time of `rotviz render` for the default figure at 1920x1080, median of N runs
# (default 5), side by side with a matplotlib version of the same figure (cruder: no real
# depth, no lighting) when /usr/bin/python3 has matplotlib. Run after scripts/demo.sh (or any
# release build). Usage: bench/render_speed.sh [runs]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rotviz="$root/build/release/src/cli/rotviz"
runs="${1:-5}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# shellcheck source=bench/timing.sh
source "$root/bench/timing.sh"

cd "$scratch"
"$rotviz" render --size 1920x1080 -o warm.png  # page cache, not measured
rotviz_s=$(time_runs "$rotviz" render --size 1920x1080 -o fig.png)
printf 'rotviz render 1920x1080        median of %d: %.3f s\n' "$runs" "$rotviz_s"

if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  cat > peer.py <<'PY'
import math, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
import numpy as np
s = 1 / math.sqrt(3)
vi = np.array([s, -s, s]); vf = np.array([0, 0, -1.0])
a, b = (1 - s) / 2, (1 + s) / 2
R = np.array([[a, b, s], [b, a, -s], [-s, s, -s]])
wedge = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, -1, 0], [1, -1, 0], [1, -1, 1]]) * s
faces = [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [0, 3, 5, 2]]
fig = plt.figure(figsize=(19.2, 10.8), dpi=100)
ax = fig.add_subplot(projection="3d")
for points, color, alpha in ((wedge, "#a6bddb", 0.4), (wedge @ R.T, "#fdc980", 1.0)):
    ax.add_collection3d(Poly3DCollection([points[f] for f in faces], facecolor=color, alpha=alpha, edgecolor="k"))
for v, c, name in ((vi, "#1f4e9c", "$v_i$"), (vf, "#e66100", "$v_f$"), (np.array([1, 1, 0]) / math.sqrt(2) * 1.25, "#c8102e", "$p$")):
    ax.quiver(0, 0, 0, *v, color=c, linewidth=3, arrow_length_ratio=0.1)
    ax.text(*(v * 1.08), name, color=c, fontsize=18)
t = np.linspace(0, math.acos(-s), 100)
n = np.array([1, 1, 0]) / math.sqrt(2)
arc = [math.cos(x) * vi + math.sin(x) * np.cross(n, vi) + (1 - math.cos(x)) * n.dot(vi) * n for x in t]
ax.plot(*np.array(arc).T, color="#333")
ax.text(*(arc[50] * 1.1), r"$\theta = 125.26^\circ$", fontsize=18)
for k, name in enumerate("xyz"):
    e = np.eye(3)[k] * 1.3
    ax.quiver(0, 0, 0, *e, color="gray", linewidth=1, arrow_length_ratio=0.05)
    ax.text(*(e * 1.05), name, fontsize=16)
ax.view_init(elev=25, azim=-120)
ax.set_axis_off()
fig.savefig(sys.argv[1])
PY
  /usr/bin/python3 peer.py warm-mpl.png
  mpl_s=$(time_runs /usr/bin/python3 peer.py mpl.png)
  printf 'matplotlib (cruder figure)     median of %d: %.3f s\n' "$runs" "$mpl_s"
  printf 'ratio matplotlib / rotviz: %.2f\n' "$(echo "$mpl_s / $rotviz_s" | bc -l)"
else
  echo "matplotlib not found for /usr/bin/python3 (apt-get install python3-matplotlib) - peer skipped"
fi
