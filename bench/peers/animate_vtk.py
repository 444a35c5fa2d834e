# The default figure's animation in VTK 9 (offscreen, 4x MSAA, vtkPNGWriter): the peer of
# `rotviz animate` in bench/animate_speed.sh; run under xvfb-run. Usage: FRAMES OUT_PATTERN
import math, sys
import numpy as np
import vtk
frames, out = int(sys.argv[1]), sys.argv[2]
s = 1 / math.sqrt(3)
vi = np.array([s, -s, s]); n = np.array([1.0, 1.0, 0.0]) / math.sqrt(2); theta = math.acos(-s)
def rot(axis, a):
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K
def matrix4(R):
    m = vtk.vtkMatrix4x4()
    for i in range(3):
        for j in range(3):
            m.SetElement(i, j, R[i, j])
    return m
def arrow_actor(tip, color, radius):
    src = vtk.vtkArrowSource(); src.SetShaftResolution(40); src.SetTipResolution(40)
    src.SetShaftRadius(radius); src.SetTipRadius(radius * 3); src.SetTipLength(0.15)
    mapper = vtk.vtkPolyDataMapper(); mapper.SetInputConnection(src.GetOutputPort())
    actor = vtk.vtkActor(); actor.SetMapper(mapper); actor.GetProperty().SetColor(*color)
    place_arrow(actor, tip); return actor
def place_arrow(actor, tip):
    length = np.linalg.norm(tip); x = tip / length
    helper = np.array([0, 0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0, 0])
    y = np.cross(helper, x); y /= np.linalg.norm(y); z = np.cross(x, y)
    R = np.column_stack([x * length, y * length, z * length])
    actor.SetUserMatrix(matrix4(R))
points = np.array([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, -1, 0], [1, -1, 0], [1, -1, 1]]) * s
faces = [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [0, 3, 5, 2]]
def wedge(color, opacity):
    pts = vtk.vtkPoints()
    for p in points: pts.InsertNextPoint(*p)
    cells = vtk.vtkCellArray()
    for f in faces:
        cells.InsertNextCell(len(f))
        for i in f: cells.InsertCellPoint(i)
    poly = vtk.vtkPolyData(); poly.SetPoints(pts); poly.SetPolys(cells)
    mapper = vtk.vtkPolyDataMapper(); mapper.SetInputData(poly)
    actor = vtk.vtkActor(); actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color); actor.GetProperty().SetOpacity(opacity)
    actor.GetProperty().EdgeVisibilityOn(); actor.GetProperty().SetEdgeColor(0.1, 0.1, 0.1)
    return actor
ren = vtk.vtkRenderer(); ren.SetBackground(1, 1, 1)
win = vtk.vtkRenderWindow(); win.SetOffScreenRendering(1); win.SetSize(1280, 720)
win.SetMultiSamples(4); win.AddRenderer(ren)
for k in range(3):
    ren.AddActor(arrow_actor(np.eye(3)[k] * 1.3, (0.45, 0.45, 0.47), 0.004))
ren.AddActor(arrow_actor(vi, (0.12, 0.31, 0.61), 0.012))
ren.AddActor(arrow_actor(1.25 * n, (0.78, 0.06, 0.18), 0.014))
ren.AddActor(wedge((0.62, 0.72, 0.86), 0.42))
after = wedge((0.99, 0.79, 0.5), 1.0); ren.AddActor(after)
moving = arrow_actor(vi, (0.9, 0.38, 0.0), 0.012); ren.AddActor(moving)
arc_points = vtk.vtkPoints(); arc_line = vtk.vtkPolyData()
tube = vtk.vtkTubeFilter(); tube.SetInputData(arc_line); tube.SetRadius(0.006); tube.SetNumberOfSides(16)
arc_mapper = vtk.vtkPolyDataMapper(); arc_mapper.SetInputConnection(tube.GetOutputPort())
arc = vtk.vtkActor(); arc.SetMapper(arc_mapper); arc.GetProperty().SetColor(0.22, 0.22, 0.25); ren.AddActor(arc)
labels = []
for text, pos in (("x", [1.35, 0, 0]), ("y", [0, 1.35, 0]), ("z", [0, 0, 1.35]), ("v_i", vi * 1.08), ("p", 1.3 * n)):
    t = vtk.vtkBillboardTextActor3D(); t.SetInput(text); t.SetPosition(*pos)
    t.GetTextProperty().SetFontSize(24); t.GetTextProperty().SetColor(0.1, 0.1, 0.1); ren.AddActor(t)
angle_label = vtk.vtkBillboardTextActor3D(); angle_label.GetTextProperty().SetFontSize(24)
angle_label.GetTextProperty().SetColor(0.1, 0.1, 0.1); ren.AddActor(angle_label)
cam = ren.GetActiveCamera(); az, el = math.radians(-120), math.radians(25)
cam.SetFocalPoint(0, 0, 0); cam.SetPosition(5 * math.cos(el) * math.cos(az), 5 * math.cos(el) * math.sin(az), 5 * math.sin(el))
cam.SetViewUp(0, 0, 1); cam.SetViewAngle(28)
grab = vtk.vtkWindowToImageFilter(); grab.SetInput(win)
writer = vtk.vtkPNGWriter(); writer.SetInputConnection(grab.GetOutputPort())
first = True
for k in range(frames):
    t = k / max(1, frames - 1); R = rot(n, t * theta)
    after.SetUserMatrix(matrix4(R)); place_arrow(moving, R @ vi)
    center = vi.dot(n) * n
    arc_points = vtk.vtkPoints(); lines = vtk.vtkCellArray(); count = max(2, int(64 * t) + 2)
    lines.InsertNextCell(count)
    for j in range(count):
        p = center + rot(n, t * theta * j / (count - 1)) @ (vi - center)
        arc_points.InsertNextPoint(*p); lines.InsertCellPoint(j)
    arc_line.SetPoints(arc_points); arc_line.SetLines(lines); arc_line.Modified()
    mid = center + rot(n, t * theta / 2) @ (vi - center)
    angle_label.SetInput("theta = %.2f" % math.degrees(t * theta)); angle_label.SetPosition(*(mid * 1.15))
    if first:  # framed once for the whole sequence, on the union of all poses
        ren.ResetCamera(-0.45, 1.35, -0.45, 1.35, -1.1, 1.35); first = False
    win.Render(); grab.Modified()
    writer.SetFileName(out % k); writer.Write()
