#!/usr/bin/env python3
"""Writes contact_sheet.json: every still scene of the gallery as a panel of one figure (the
picture in README.md, rendered by rotviz itself: rotviz render --scene contact_sheet.json).
Run after adding a gallery scene; the test suite renders the sheet like the other scenes."""
import glob
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
panel_keys = ["rotation", "vector", "mesh", "labels", "figure", "objects", "camera", "style", "title"]
panels = []
for path in sorted(glob.glob(os.path.join(here, "*.json"))):
    name = os.path.basename(path)
    if name == "contact_sheet.json":
        continue
    scene = json.load(open(path))
    if "panels" in scene:
        continue  # panels do not nest
    panels.append({k: v for k, v in scene.items() if k in panel_keys})
sheet = {"image": {"size": [1600, 1200]}, "style": {"font_scale": 1.6},
         "panels": panels, "layout": {"columns": 4, "spacing": 12}}
with open(os.path.join(here, "contact_sheet.json"), "w") as f:
    json.dump(sheet, f, indent=1)
    f.write("\n")
print(len(panels), "panels")
