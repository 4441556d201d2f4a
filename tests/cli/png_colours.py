#!/usr/bin/env python3
"""The pixels of an 8-bit RGB/RGBA PNG (non-interlaced, as libpng and cairo write them), decoded with the
standard library alone, for the CLI tests: `png_colours.py FILE` prints "width height"; with
`--regions` it prints, for the image's regions, the fractions of grain pixels (not the white background)
(nor the grey frozen bottom) that are yellowish (omega/Omega near 1 on viridis) and purplish (near 0)."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise SystemExit(f"{path}: not 8-bit RGB(A) non-interlaced")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):  # undo the per-row filters (PNG spec, section 9)
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def yellowish(p): return p[0] > 140 and p[1] > 140 and p[2] < 0.6 * p[1]
def purplish(p): return p[2] > p[1] + 30 and p[0] > p[1] + 15
def background(p): return min(p) > 235
def grey(p): return max(p) - min(p) < 14  # the frozen bottom (and the background)


def fractions(rows, x0, x1, y0, y1):
    grain = yel = pur = 0
    for row in rows[y0:y1]:
        for p in row[x0:x1]:
            if background(p) or grey(p): continue
            grain += 1
            yel += yellowish(p)
            pur += purplish(p)
    return grain, yel / max(grain, 1), pur / max(grain, 1)


if __name__ == "__main__":
    w, h, rows = read_png(sys.argv[1])
    print(w, h)
    if "--regions" in sys.argv:
        # the whole picture; the middle fifth of the width, lower half (the cut face at the axis, above
        # the disk); the outer tenths of the width (the cell's sides by the outer wall)
        for name, box in [("all", (0, w, 0, h)), ("axis_low", (2 * w // 5, 3 * w // 5, h // 2, h)),
                          ("sides", (0, w // 10, 0, h)), ("sides_r", (9 * w // 10, w, 0, h))]:
            g, y, p = fractions(rows, *box)
            print(f"{name} {g} {y:.4f} {p:.4f}")
