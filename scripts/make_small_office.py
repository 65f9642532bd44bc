#!/usr/bin/env python3
"""Draws the project's own demo world, datasets/small_office/ (no third-party data).

A 20 m x 12 m office at 0.05 m/pixel: a corridor along the middle, three offices above it,
two offices and a meeting room below it, 1 m doors from every room to the corridor.
  small_office.png                  the plan (black walls, white free space)
  small_office_gt_segmentation.png  the same with every doorway closed (rooms = free regions)
Only the Python standard library is used (PNG written with zlib).
"""
import os
import struct
import sys
import zlib

RES = 0.05
W, H = 400, 240  # pixels (20 m x 12 m)
WALL = 3         # wall thickness in pixels (0.15 m)


def png(path, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def draw(close_doors):
    img = [[255] * W for _ in range(H)]

    def box(x0, y0, x1, y1, v=0):  # metres, y up from the bottom edge
        c0, c1 = int(round(x0 / RES)), int(round(x1 / RES))
        r0, r1 = H - int(round(y1 / RES)), H - int(round(y0 / RES))
        for r in range(max(0, r0), min(H, r1)):
            for c in range(max(0, c0), min(W, c1)):
                img[r][c] = v

    t = WALL * RES
    # Outer walls.
    box(0, 0, 20, t); box(0, 12 - t, 20, 12); box(0, 0, t, 12); box(20 - t, 0, 20, 12)
    # Corridor walls at y = 5 and y = 7 (corridor 2 m wide).
    box(0, 5 - t / 2, 20, 5 + t / 2); box(0, 7 - t / 2, 20, 7 + t / 2)
    # Offices above: walls at x = 6.5 and 13.
    box(6.5 - t / 2, 7, 6.5 + t / 2, 12); box(13 - t / 2, 7, 13 + t / 2, 12)
    # Below: walls at x = 5 and 10 (meeting room 10..20).
    box(5 - t / 2, 0, 5 + t / 2, 5); box(10 - t / 2, 0, 10 + t / 2, 5)
    # A pillar in the meeting room and a cupboard in an office: corners for the lasers.
    box(14.5, 2.0, 15.0, 2.5); box(1.0, 10.8, 2.2, 11.85)
    # Doors (1 m) from each room to the corridor.
    doors_top = [2.0, 9.0, 16.0]
    doors_bottom = [2.5, 7.0, 12.0]
    for x in doors_top:
        box(x, 7 - t, x + 1.0, 7 + t, 0 if close_doors else 255)
    for x in doors_bottom:
        box(x, 5 - t, x + 1.0, 5 + t, 0 if close_doors else 255)
    return img


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "datasets", "small_office")
    os.makedirs(out, exist_ok=True)
    png(os.path.join(out, "small_office.png"), draw(False))
    png(os.path.join(out, "small_office_gt_segmentation.png"), draw(True))


if __name__ == "__main__":
    main()
