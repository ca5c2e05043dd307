#!/usr/bin/env python3
"""Makes a large painting's maps for scripts/web-large.sh: colour.png (8-bit RGB), height.png (16-bit gray) and
normal.png (OpenGL convention, y up) of SIDE x SIDE texels, from the same cheap procedural pattern as
WebPageLargeTest (brush-stroke-like ridges and a slow colour wash), in bands of rows to keep the memory low.
Usage: scripts/web-large.py SIDE DIR [DEPTH_PX]"""
import sys
import numpy as np
from PIL import Image

side, out = int(sys.argv[1]), sys.argv[2]
depth = float(sys.argv[3]) if len(sys.argv) > 3 else 6.0
Image.MAX_IMAGE_PIXELS = None
x = np.arange(side, dtype=np.float64)


def heights(rows):
    y = rows[:, None]
    return (0.5 + 0.3 * np.sin(2 * np.pi * (x + 0.4 * y) / 61.0) * np.sin(2 * np.pi * y / 173.0)
            + 0.2 * np.sin(2 * np.pi * (x - y) / 389.0))


colour = np.empty((side, side, 3), np.uint8)
height = np.empty((side, side), np.uint16)
normal = np.empty((side, side, 3), np.uint8)
band = 1024
for y0 in range(0, side, band):
    y1 = min(side, y0 + band)
    rows = np.arange(y0, y1, dtype=np.float64)
    y = rows[:, None]
    colour[y0:y1, :, 0] = (130 + 90 * np.sin(x / 301.0) + 0 * y).astype(np.uint8)
    colour[y0:y1, :, 1] = (120 + 80 * np.cos(y / 257.0) + 0 * x).astype(np.uint8)
    colour[y0:y1, :, 2] = (110 + 60 * np.sin((x + y) / 419.0)).astype(np.uint8)
    # one row either side for the central differences, clamped at the edges
    ext = np.arange(max(0, y0 - 1), min(side, y1 + 1), dtype=np.float64)
    h = np.clip(heights(ext), 0, 1)
    h16 = np.round(h * 65535).astype(np.uint16)
    top = 1 if y0 > 0 else 0
    height[y0:y1] = h16[top:top + (y1 - y0)]
    hq = h16.astype(np.float64) / 65535  # the normals of the height as written
    gx = np.gradient(hq, axis=1) * depth
    gy = np.gradient(hq, axis=0) * depth
    n = np.stack([-gx, gy, np.ones_like(gx)], axis=-1)  # y up: the row index grows down
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    normal[y0:y1] = np.round((n[top:top + (y1 - y0)] + 1) * 127.5).clip(0, 255).astype(np.uint8)
Image.fromarray(colour).save(out + '/colour.png', compress_level=1)
del colour
Image.fromarray(normal).save(out + '/normal.png', compress_level=1)
del normal
Image.fromarray(height).save(out + '/height.png', compress_level=1)
