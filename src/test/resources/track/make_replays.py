#!/usr/bin/env python3
"""Writes the head-tracking replay sequences used by the tests in org.treps.track.

Each sequence is a folder of 8-bit grayscale PNG frames (0000.png, 0001.png, ...) plus
truth.csv with one row per frame: frame, time_s, present, eye_x, eye_y, face_w.
eye_x, eye_y is the midpoint between the pupils in frame pixels (unmirrored), face_w
the face width in pixels (used to normalise errors), present 0 when no face is in the frame.

Source pictures (all from scikit-image's data folder, `pip install scikit-image`):
  astronaut - Eileen Collins, NASA Great Images; no known copyright, public domain.
  brick, gravel - CC0 textures (CC0Textures), used as textured backgrounds.

Run from this folder:  python3 make_replays.py   (deterministic: every random source is seeded)
"""
import csv
import math
import os
import shutil

import numpy as np
from PIL import Image
import skimage.data

# pupils of the astronaut in the 512x512 original, measured by eye on a 2x enlargement
LEFT_PUPIL = (202.5, 100.0)
RIGHT_PUPIL = (247.5, 102.5)
EYE_MID = ((LEFT_PUPIL[0] + RIGHT_PUPIL[0]) / 2, (LEFT_PUPIL[1] + RIGHT_PUPIL[1]) / 2)
FACE_WIDTH = 104.0          # cheek to cheek at eye height in the original
HEAD_CENTRE = (228.0, 125.0)  # centre of the ellipse that cuts the head out
HEAD_AXES = (92.0, 118.0)

ASTRONAUT = np.asarray(Image.fromarray(skimage.data.astronaut()).convert("L"), dtype=np.float32)


def head_alpha():
    """Feathered ellipse around the head, so no hard photo edge sits next to the face."""
    h, w = ASTRONAUT.shape
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    r = np.sqrt(((xx - HEAD_CENTRE[0]) / HEAD_AXES[0]) ** 2 + ((yy - HEAD_CENTRE[1]) / HEAD_AXES[1]) ** 2)
    return np.clip((1.08 - r) / 0.12, 0.0, 1.0)


ALPHA = head_alpha()


def paste_face(canvas, eye_x, eye_y, scale, angle_deg):
    """Warps the astronaut so her eye midpoint lands at (eye_x, eye_y), scaled and turned in plane."""
    a = math.radians(angle_deg)
    c, s = math.cos(a) / scale, math.sin(a) / scale
    # inverse map: output pixel -> source pixel (rotation about the eye midpoint)
    h, w = canvas.shape
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    dx, dy = xx - eye_x, yy - eye_y
    sx = EYE_MID[0] + c * dx + s * dy
    sy = EYE_MID[1] - s * dx + c * dy
    src = sample(ASTRONAUT, sx, sy)
    alpha = sample(ALPHA, sx, sy)
    canvas[:] = canvas * (1 - alpha) + src * alpha


def sample(img, sx, sy):
    """Bilinear lookup with zero outside the image."""
    h, w = img.shape
    x0 = np.floor(sx).astype(int)
    y0 = np.floor(sy).astype(int)
    fx, fy = sx - x0, sy - y0
    out = np.zeros(sx.shape, dtype=np.float32)
    for ox, oy, wgt in ((0, 0, (1 - fx) * (1 - fy)), (1, 0, fx * (1 - fy)), (0, 1, (1 - fx) * fy), (1, 1, fx * fy)):
        xi, yi = x0 + ox, y0 + oy
        ok = (xi >= 0) & (xi < w) & (yi >= 0) & (yi < h)
        out[ok] += img[yi[ok], xi[ok]] * wgt[ok]
    return out


def plain(w, h):
    """A soft wall-like gradient rather than a flat colour."""
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    return 120 + 40 * (xx / w) + 20 * (yy / h)


def textured(w, h, name):
    tex = getattr(skimage.data, name)()
    img = Image.fromarray(tex).resize((w, h), Image.BILINEAR)
    return 0.6 * np.asarray(img, dtype=np.float32) + 50


def write(name, frames, truth, fps):
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    for i, f in enumerate(frames):
        Image.fromarray(np.clip(f + 0.5, 0, 255).astype(np.uint8)).save(os.path.join(folder, "%04d.png" % i), optimize=True)
    with open(os.path.join(folder, "truth.csv"), "w", newline="") as out:
        wr = csv.writer(out)
        wr.writerow(["frame", "time_s", "present", "eye_x", "eye_y", "face_w"])
        for i, (present, ex, ey, fw) in enumerate(truth):
            wr.writerow([i, "%.4f" % (i / fps), present, "%.2f" % ex, "%.2f" % ey, "%.2f" % fw])


def sequence(name, w, h, n, fps, background, path, extra=None):
    """path(i) -> (present, eye_x, eye_y, scale, angle); extra(i, canvas) may paint distractors."""
    frames, truth = [], []
    for i in range(n):
        canvas = background(i).copy()
        present, ex, ey, scale, angle = path(i)
        if present:
            paste_face(canvas, ex, ey, scale, angle)
        if extra:
            extra(i, canvas)
        frames.append(canvas)
        truth.append((present, ex if present else 0, ey if present else 0, FACE_WIDTH * scale if present else 0))
    write(name, frames, truth, fps)


def main():
    rng = np.random.default_rng(20100)
    wall = plain(320, 240)

    # a still head: sub-pixel sway and a flickering lamp, as a real still head in front of a webcam; it steps in over
    # the first 0.2 s (a face that never moved is a portrait on the wall to the tracker, and owns nothing after 0.2 s)
    sway = rng.normal(0, 0.25, size=(45, 2))
    flicker = rng.normal(0, 2.0, size=45)
    sequence("still", 320, 240, 45, 30, lambda i: wall + flicker[i],
             lambda i: (1, 160 + 3 * max(0, 6 - i) + sway[i, 0], 105 + sway[i, 1], 0.6, 0.0))

    # a head moving along a Lissajous path while coming closer and moving away
    def moving(i):
        t = i / 48.0
        return 1, 160 + 70 * math.sin(2 * math.pi * t), 110 + 30 * math.sin(4 * math.pi * t + 0.5), \
            0.55 + 0.12 * math.sin(2 * math.pi * t + 1.0), 0.0
    sequence("moving", 320, 240, 48, 30, lambda i: wall, moving)

    # the same kind of path at 160x120 over brick: a busy background that cascades can mistake for faces
    brick = textured(160, 120, "brick")
    sequence("textured", 160, 120, 30, 30, lambda i: brick,
             lambda i: (1, 80 + 30 * math.sin(2 * math.pi * i / 30), 52 + 8 * math.cos(2 * math.pi * i / 30), 0.45, 0.0))

    # the head rolls from -35 to +35 degrees and back: cascades lose it past about 15-20 degrees
    sequence("tilted", 320, 240, 30, 30, lambda i: wall,
             lambda i: (1, 160, 110, 0.6, 35 * math.sin(2 * math.pi * i / 30)))

    # a head that steps in over 0.2 s and stands still; on frame 15 alone a much larger face appears in the background
    # (a poster, a passer-by)
    def poster(i, canvas):
        if i == 15:
            paste_face(canvas, 250, 95, 1.25, 0.0)
    sequence("false_positive", 320, 240, 30, 30, lambda i: wall,
             lambda i: (1, 90 + 3 * max(0, 6 - i), 120, 0.6, 0.0), poster)

    # at 10 fps: face for 1.5 s, gone for 2.5 s, then back somewhere else for 1 s; each time the visitor steps in
    # over 0.3 s and then stands still
    def loss(i):
        if i < 15:
            return 1, 110 + 6 * max(0, 3 - i), 100, 0.6, 0.0
        if i < 40:
            return 0, 0, 0, 0, 0
        return 1, 210 - 6 * max(0, 43 - i), 120, 0.6, 0.0
    sequence("loss", 320, 240, 50, 10, lambda i: wall, loss)


if __name__ == "__main__":
    main()
