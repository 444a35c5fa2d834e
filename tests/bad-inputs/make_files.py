#!/usr/bin/env python3
"""Writes the broken input files of the bad-input corpus into files/ (run once; the files are
committed). Each is broken in one way, named by its file name."""
import math
import os
import struct
import zlib

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")
os.makedirs(here, exist_ok=True)


def write(name, data):
    with open(os.path.join(here, name), "wb") as f:
        f.write(data)


def chunk(kind, data, crc=None):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", crc if crc is not None else zlib.crc32(body))


def png(width, height, rows=None, crc_of_idat=None):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    raw = rows if rows is not None else b"".join(b"\0" + b"\x80\x40\x20" * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
            chunk(b"IDAT", zlib.compress(raw), crc_of_idat) + chunk(b"IEND", b""))


good = png(8, 6)
write("ok.png", good)
write("ok-other.png", png(8, 6, b"".join(b"\0" + b"\x10\x90\x20" * 8 for _ in range(6))))
write("truncated.png", good[: len(good) // 2])
write("bad-crc.png", png(8, 6, crc_of_idat=0x12345678))
write("huge-dimensions.png", png(1 << 30, 1 << 30, rows=b"\0\0\0\0"))
write("zero-size.png", png(0, 0, rows=b""))
write("not-a-png.png", b"this is a text file, not a PNG\n")
write("empty.png", b"")
# A sound scene, for cases where another input is what is wrong.
write("scene-ok.json", b'{"image": {"size": [64, 48]}}')
# A scene whose unknown key holds terminal escapes (ESC [2J clears the screen).
write("scene-escape-key.json", b'{"\\u001b[2Jcamera": {}}')
# A label with a command the markup does not know, and a title whose brace is not closed.
write("scene-label-unknown-command.json", b'{"objects": [{"type": "label", "label": "\\\\frac{1}{2}"}]}')
write("scene-title-open-brace.json", b'{"title": "v_{i"}')
# An 8x6 RGB header whose data inflates to 4 MiB (a decompression bomb).
write("bomb.png", png(8, 6, rows=bytes(4 << 20)))

write("garbage.ply", bytes((i * 7919 + 13) % 256 for i in range(600)))
write("garbage.glb", b"glTF" + bytes((i * 31 + 5) % 256 for i in range(300)))
write("empty.stl", b"")
stl = b" " * 80 + struct.pack("<I", 1) + struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, math.nan, 1, 0) + b"\0\0"
write("nan-vertex.stl", stl)
write("truncated.stl", b" " * 80 + struct.pack("<I", 1000) + struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\0\0")
write("huge-index.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1000000000\n")
write("points-only.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\n")
write("truncated.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2")
write("inf-vertex.obj", b"v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n")
write("degenerate.obj", b"v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n")
# Found by fuzz/mesh_fuzz: assimp 5.2 aborts (ai_assert in TriangulateProcess) unless the
# scene is validated first.
write("bad-primitive-types.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\x020 1 0\n3 0 1 2\n")

# Scene files.
write("scene-bad-colour.json", b'{"image": {"background": "blu"}}\n')
write("scene-unknown-key.json", b'{"camera": {"veiw": [10, 20]}}\n')
write("scene-not-json.json", b'{"image": {"size": [3, }\n')
write("scene-array.json", b'[1, 2, 3]\n')
write("scene-deep.json", b'{"camera": ' + b'[' * 40 + b']' * 40 + b'}\n')
write("scene-bad-rotation.json", b'{"rotation": [{"axis": [0, 0, 0], "angle": 30}]}\n')
write("scene-bad-mesh.json", b'{"mesh": "garbage.ply"}\n')
write("scene-zero-frames.json", b'{"animation": {"frames": 0}}\n')
write("scene-binary.json", bytes(range(256)))
# Untrusted scenes: a "secret" that no message may quote, as a file that is not
# JSON, as a mesh assimp reads as Quick3D, and as a long value; a scene naming a file outside.
secret = b"root:x:0:0:sk-FAKE-0123456789:/root:/bin/bash\n"
write("secret.json", secret)
write("secret.q3o", secret)
write("scene-long-value.json", b'{"image": {"background": "sk-FAKE-api-key-0123456789"}}\n')
write("scene-mesh-outside.json", b'{"mesh": "../outside/body.obj"}\n')
# A mask smaller than the images it masks.
write("small-mask.png", png(4, 3))
