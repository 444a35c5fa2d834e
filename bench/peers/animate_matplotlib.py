# The default figure's 120-frame animation in matplotlib (Agg): the peer of `rotviz animate`
# in bench/animate_speed.sh. Cruder: no real depth order, no lighting. Usage: FRAMES OUT_PATTERN
import os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_default_figure import draw
frames, out = int(sys.argv[1]), sys.argv[2]
fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
ax = fig.add_subplot(projection="3d")
for k in range(frames):
    ax.cla()
    draw(ax, k / max(1, frames - 1))
    fig.savefig(out % k)
