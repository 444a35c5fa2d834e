# Writes the PNGs of the PNG decoder's tests (tests/image/png_test.cpp): 8-bit grey, grey+alpha,
# RGB and RGBA, 37x23 pixels of seeded noise, each row with the next filter type (0-4 in turn),
# so that every filter of every colour type is decoded. Run with any python3; commit the PNGs.
import random
import struct
import zlib

def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

def write(name, colour, bpp, width=37, height=23, seed=1):
    rng = random.Random(seed)
    rows = [[rng.randrange(256) for _ in range(width * bpp)] for _ in range(height)]
    raw = bytearray()
    prev = [0] * (width * bpp)
    for y, row in enumerate(rows):
        f = y % 5
        raw.append(f)
        for i, x in enumerate(row):
            a = row[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            predictor = [0, a, b, (a + b) // 2, paeth(a, b, c)][f]
            raw.append((x - predictor) % 256)
        prev = row
    header = struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
    data = zlib.compress(bytes(raw), 9)
    # Two IDAT chunks: the decoder must join them.
    png += chunk(b"IDAT", data[: len(data) // 2]) + chunk(b"IDAT", data[len(data) // 2 :])
    png += chunk(b"IEND", b"")
    open(name, "wb").write(png)

write("filtered-grey.png", 0, 1)
write("filtered-grey-alpha.png", 4, 2)
write("filtered-rgb.png", 2, 3)
write("filtered-rgba.png", 6, 4)
