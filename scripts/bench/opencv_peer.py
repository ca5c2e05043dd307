#!/usr/bin/env python3
"""The Standard chain written the plain way with OpenCV: the peer `treps build` is timed against.

Reads painting.xml, decodes the atlas pages with cv2.imread, and per stroke takes the average gray
(times alpha), the Sobel gradient magnitude normalised by its maximum, mixes the two 50/50 and scales
them into a height band rising linearly with paint order (0.2 .. 1.0); stamps are alpha-blended onto
the canvas in paint order (coverage times strokeAlpha 0.4). Normals are the four-cross ones
(central differences, strength 8), written like TRePS writes them: height 8-bit gray, normal RGB.

With --image FILE it runs the Simple chain on a plain image instead (grayscale is the height).
Not bit-identical to TRePS (float32 rounding differs); it is the same work, for timing.

usage: opencv_peer.py PAINTING_DIR HEIGHT.png NORMAL.png
       opencv_peer.py --image IN.png NORMAL.png
"""
import sys
import xml.etree.ElementTree as ET

import cv2
import numpy as np

STRENGTH = 8.0


def normals_png(height, path):
    z = np.pad(height, 1, mode="edge")
    half = STRENGTH * 0.5
    nx = half * (z[1:-1, :-2] - z[1:-1, 2:])
    ny = half * (z[2:, 1:-1] - z[:-2, 1:-1])
    inv = 1.0 / np.sqrt(nx * nx + ny * ny + 1.0)
    rgb = np.stack([nx * inv, ny * inv, inv], axis=-1)
    enc = np.clip(np.rint((rgb + 1) * 127.5), 0, 255).astype(np.uint8)
    cv2.imwrite(path, enc[:, :, ::-1])  # OpenCV writes BGR


def stroke_painting(folder, height_png, normal_png):
    root = ET.parse(folder + "/painting.xml").getroot()
    w, h = int(root.get("width")), int(root.get("height"))
    pages = {a.get("id"): cv2.imread(folder + "/" + a.get("file"), cv2.IMREAD_UNCHANGED) for a in root.iter("atlas")}
    strokes = root.findall("stroke")
    canvas = np.zeros((h, w), np.float32)
    n = len(strokes)
    for i, s in enumerate(strokes):
        sx, sy, sw, sh = (int(s.get(k)) for k in ("sx", "sy", "w", "h"))
        x, y = int(s.get("x")), int(s.get("y"))
        bgra = pages[s.get("atlas")][sy:sy + sh, sx:sx + sw].astype(np.float32)
        alpha = bgra[:, :, 3] / 255.0
        gray = np.minimum(1.0, bgra[:, :, :3].mean(axis=2) * alpha / 255.0)
        gx = cv2.Sobel(gray, cv2.CV_32F, 1, 0, ksize=3, borderType=cv2.BORDER_REPLICATE)
        gy = cv2.Sobel(gray, cv2.CV_32F, 0, 1, ksize=3, borderType=cv2.BORDER_REPLICATE)
        edge = cv2.magnitude(gx, gy)
        m = edge.max()
        if m > 0:
            edge /= m
        cap = 0.2 + 0.8 * (i / (n - 1) if n > 1 else 1.0)
        stamp = cap * np.clip(0.5 * gray + 0.5 * edge, 0, 1)
        weight = alpha * 0.4
        x0, y0, x1, y1 = max(0, -x), max(0, -y), min(sw, w - x), min(sh, h - y)
        if x1 <= x0 or y1 <= y0:
            continue
        dst = canvas[y + y0:y + y1, x + x0:x + x1]
        a = weight[y0:y1, x0:x1]
        dst *= 1 - a
        dst += stamp[y0:y1, x0:x1] * a
    cv2.imwrite(height_png, np.rint(np.clip(canvas, 0, 1) * 255).astype(np.uint8))
    normals_png(canvas, normal_png)


def plain_image(image, normal_png):
    bgr = cv2.imread(image, cv2.IMREAD_COLOR)
    height = bgr.astype(np.float32).mean(axis=2) / 255.0
    normals_png(height, normal_png)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--image":
        plain_image(sys.argv[2], sys.argv[3])
    elif len(sys.argv) == 4:
        stroke_painting(sys.argv[1], sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
