# The default figure as a still in matplotlib's mplot3d: the peer of `rotviz render` (and of
# rotviz.Scene().save) in bench/python_speed.sh, at 1600x1200 for a PNG, or a vector PDF.
# Cruder: no real depth order (v_f is drawn over or under the body by whole artists), no
# lighting. Usage: OUT.png|OUT.pdf
import os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_default_figure import draw
fig = plt.figure(figsize=(16, 12), dpi=100)
draw(fig.add_subplot(projection="3d"), 1.0, "$v_f$")
fig.savefig(sys.argv[1])
