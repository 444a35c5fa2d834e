# The default figure drawn by matplotlib's mplot3d at time t of its motion, shared by the peers
# still_matplotlib.py and animate_matplotlib.py. Cruder than rotviz's: no real depth order (whole
# artists are drawn over or under each other), no lighting.
import math
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
import numpy as np

s = 1 / math.sqrt(3)
vi = np.array([s, -s, s]); n = np.array([1.0, 1.0, 0.0]) / math.sqrt(2); theta = math.acos(-s)
wedge = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, -1, 0], [1, -1, 0], [1, -1, 1]]) * s
faces = [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [0, 3, 5, 2]]


def rot(a):
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K


def draw(ax, t, moving_name="$v$"):
    R = rot(t * theta)
    for points, color, alpha in ((wedge, "#a6bddb", 0.4), (wedge @ R.T, "#fdc980", 1.0)):
        ax.add_collection3d(Poly3DCollection([points[f] for f in faces], facecolor=color,
                                             alpha=alpha, edgecolor="k"))
    for v, c, name in ((vi, "#1f4e9c", "$v_i$"), (R @ vi, "#e66100", moving_name),
                       (1.25 * n, "#c8102e", "$p$")):
        ax.quiver(0, 0, 0, *v, color=c, linewidth=3, arrow_length_ratio=0.1)
        ax.text(*(v * 1.08), name, color=c, fontsize=18)
    center = vi.dot(n) * n
    arc = np.array([center + rot(t * theta * j / 63) @ (vi - center) for j in range(64)])
    ax.plot(*arc.T, color="#333")
    ax.text(*(arc[32] * 1.1), r"$\theta = %.2f^\circ$" % math.degrees(t * theta), fontsize=18)
    for j, name in enumerate("xyz"):
        e = np.eye(3)[j] * 1.3
        ax.quiver(0, 0, 0, *e, color="gray", linewidth=1, arrow_length_ratio=0.05)
        ax.text(*(e * 1.05), name, fontsize=16)
    ax.set_xlim(-0.45, 1.35); ax.set_ylim(-0.45, 1.35); ax.set_zlim(-1.1, 1.35)
    ax.view_init(elev=25, azim=-120)
    ax.set_axis_off()
