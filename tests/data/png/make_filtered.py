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

# Security cases: palette indices past the palette, plain and interlaced (2x1 and
# 3x3, one red entry with alpha 128 from tRNS; every other index is out of range), and a
# decompression bomb: an 8x8 RGBA header whose data inflates to 16 MiB.
def write_raw(name, width, height, depth, colour, raw, interlace=0, extra=b""):
    header = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra
    png += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    open(name, "wb").write(png)

palette = chunk(b"PLTE", bytes([255, 0, 0])) + chunk(b"tRNS", bytes([128]))
write_raw("palette-index-past-end.png", 2, 1, 8, 3, [0, 0, 7], extra=palette)
# Adam7 on 3x3: pass 1 has pixel (0,0); pass 6 has (1,0); pass 7 has row 1 (three pixels);
# passes 4 and 5 give (2,0) and (0,2),(2,2)... written here as each pass's rows of indices.
passes = [[[0]], [], [], [[9]], [[0, 9]], [[9], [9]], [[0, 9, 0]]]
raw = []
for rows in passes:
    for row in rows:
        raw += [0] + row
write_raw("palette-index-past-end-interlaced.png", 3, 3, 8, 3, raw, interlace=1, extra=palette)
write_raw("bomb-rgba.png", 8, 8, 8, 6, bytes(16 << 20))
write_raw("bomb-palette.png", 8, 8, 8, 3, bytes(16 << 20), extra=palette)
