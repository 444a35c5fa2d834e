#!/usr/bin/python3
"""Counts, from the manifests, what the labels of the gallery and the default figure collide with.

For every scene of examples/gallery/ (an animation's middle frame) and the default figure, at
three sizes, it renders with --manifest and counts, from the anchors' boxes in pixels:
  labels   pairs of labels whose text boxes overlap;
  heads    a label's text box over an arrowhead's box (head_box: every arrow's head at its tip);
  edge     a label's text box leaving the image;
  far      a label whose box is farther from its anchor than twice its height (measured from
           the nearer of the anchor and the head box there: a label kept beyond a sight
           marker's ring stands beside the ring, as label_collision_test measures it).
Usage: bench/label_overlaps.py ROTVIZ [--json]
"""
import json
import os
import subprocess
import sys
import tempfile

SIZES = [(480, 360), (960, 720), (1600, 1200)]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def overlap(a, b):
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


def distance(point, box):
    dx = max(box[0] - point[0], 0.0, point[0] - (box[0] + box[2]))
    dy = max(box[1] - point[1], 0.0, point[1] - (box[1] + box[3]))
    return (dx * dx + dy * dy) ** 0.5


def box_distance(a, b):
    dx = max(a[0] - (b[0] + b[2]), 0.0, b[0] - (a[0] + a[2]))
    dy = max(a[1] - (b[1] + b[3]), 0.0, b[1] - (a[1] + a[3]))
    return (dx * dx + dy * dy) ** 0.5


def count(anchors, edge):
    """`edge`: the image's or the panel's box, x, y, w, h."""
    labels = [(n, a) for n, a in anchors.items() if "text_box" in a]
    heads = [(n, a["head_box"]) for n, a in anchors.items() if "head_box" in a]
    out = {"labels": 0, "heads": 0, "edge": 0, "far": 0, "found": []}
    for i, (n, a) in enumerate(labels):
        for m, b in labels[i + 1:]:
            if overlap(a["text_box"], b["text_box"]):
                out["labels"] += 1
                out["found"].append(f"{n} over {m}")
    seen = set()
    for n, a in labels:
        for m, h in heads:
            # One head may be reported at several anchors (the tip and the label there).
            key = (n, tuple(h))
            if key not in seen and overlap(a["text_box"], h):
                seen.add(key)
                out["heads"] += 1
                out["found"].append(f"{n} over the head at {m}")
        b = a["text_box"]
        if (b[0] < edge[0] or b[1] < edge[1] or b[0] + b[2] > edge[0] + edge[2]
                or b[1] + b[3] > edge[1] + edge[3]):
            out["edge"] += 1
            out["found"].append(f"{n} past the edge")
    for n, a in labels:
        away = distance(a["pixel"], a["text_box"])
        for m, h in anchors.items():
            if "head_box" in h and abs(h["pixel"][0] - a["pixel"][0]) < 0.5 \
                    and abs(h["pixel"][1] - a["pixel"][1]) < 0.5:
                away = min(away, box_distance(h["head_box"], a["text_box"]))
        if a.get("visible") and away > 2.0 * a["text_box"][3]:
            out["far"] += 1
            out["found"].append(f"{n} {away:.0f} px away ({away / a['text_box'][3]:.1f} heights)")
    return out


def main():
    rotviz = sys.argv[1]
    scenes = [None] + sorted(
        os.path.join(ROOT, "examples/gallery", f)
        for f in os.listdir(os.path.join(ROOT, "examples/gallery"))
        if f.endswith(".json") and f != "contact_sheet.json")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            name = "default" if scene is None else os.path.basename(scene)[:-5]
            for w, h in SIZES:
                manifest = os.path.join(tmp, "m.json")
                if name.startswith("animation_"):
                    cmd = [rotviz, "animate", "--scene", scene, "--range", "15:16", "--quiet",
                           "-o", os.path.join(tmp, "f_%d.png")]
                else:
                    cmd = [rotviz, "render", "-o", os.path.join(tmp, "f.png")]
                    if scene:
                        cmd += ["--scene", scene]
                cmd += ["--size", f"{w}x{h}", "--manifest", manifest]
                subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
                with open(manifest) as f:
                    m = json.load(f)
                frame = m["frames"][0] if "frames" in m else m
                # A multi-panel or titled figure: each panel in its own box.
                panels = frame.get("panels") or [{"anchors": frame["anchors"],
                                                  "box": [0, 0, m["width"], m["height"]]}]
                for k, panel in enumerate(panels):
                    c = count(panel["anchors"], panel["box"])
                    label = name if len(panels) == 1 else f"{name}[{k}]"
                    rows.append({"scene": label, "size": f"{w}x{h}", **c})
    total = {k: sum(r[k] for r in rows) for k in ("labels", "heads", "edge", "far")}
    if "--json" in sys.argv:
        print(json.dumps({"rows": rows, "total": total}, indent=1))
        return
    for r in rows:
        if r["labels"] or r["heads"] or r["edge"] or r["far"]:
            print(f"{r['scene']:28} {r['size']:>9}  " + "; ".join(r["found"]))
    print(f"{len(rows)} figures: label/label {total['labels']}, label/head {total['heads']}, "
          f"past the edge {total['edge']}, far from the anchor {total['far']}")


if __name__ == "__main__":
    main()
