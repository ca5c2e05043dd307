#!/usr/bin/env python3
"""Writes the busy-room replays (issue 21): visitors of 18-90 px in front of real photographs, as a webcam sees a gallery.

Same format as make_room_replays.py (whose visitors this reuses), but with grey JPEG frames, and truth.csv with
frame, time_s, present, eye_x, eye_y, face_w, distance_m for the visitor who should own the view. What makes these
harder than the room replays is what a real camera adds: a background of real photographs (a launch site's towers
and lamps; a wall hung with photographs), light that falls off across the room from one lamp, sensor noise, and the
blocks and ringing of a webcam's JPEG. Each frame is saved as the JPEG the camera would send (quality 70, as an
MJPEG webcam delivers it; ImageSequenceSource reads .jpg frames): as PNG the decoded frames of a busy photograph
took 45 KB each, three and a half times the JPEG, 31 MB for these six replays.
Some replays add a printed portrait on the wall: a real photograph of a face, larger than the visitor, that never
moves (the tracker must treat it as scenery).

Photographs (licences in README.md): scikit-image's rocket, coins, coffee, chelsea, hubble_deep_field and gravel;
matplotlib's grace_hopper (the portrait). `pip install scikit-image matplotlib`, then, from this folder:
python3 make_busy_replays.py   (deterministic: every random source is seeded)
"""
import io
import math
import os

import numpy as np
from PIL import Image, ImageFilter
import matplotlib.cbook
import skimage.data

import make_room_replays as room

W, H, FPS = room.W, room.H, room.FPS
JPEG_QUALITY = 70
NOISE_SIGMA = 3.0


def grey(rgb):
    return np.asarray(Image.fromarray(rgb).convert("L"), dtype=np.float32)


def fit(img, w, h):
    """Scales and centre-crops a grey picture to exactly w x h (aspect kept)."""
    ih, iw = img.shape
    s = max(w / iw, h / ih)
    im = Image.fromarray(img.astype(np.uint8)).resize((max(w, round(iw * s)), max(h, round(ih * s))), Image.BILINEAR)
    a = np.asarray(im, dtype=np.float32)
    y0, x0 = (a.shape[0] - h) // 2, (a.shape[1] - w) // 2
    return a[y0:y0 + h, x0:x0 + w]


def launch_site():
    """SpaceX's launch photo filling the frame: lattice towers, lamps, a gantry: a façade of edges at every scale."""
    return fit(grey(skimage.data.rocket()), W, H)


def photo_wall():
    """A plaster wall packed with framed photographs (coins with heads on them, a cat's face, a cup, a star field)."""
    wall = 0.35 * fit(skimage.data.gravel().astype(np.float32), W, H) + 95
    hangings = [(grey(skimage.data.coffee()), 6, 8, 104, 70), (skimage.data.coins().astype(np.float32), 118, 4, 96, 76),
                (grey(skimage.data.chelsea()), 222, 10, 94, 64), (grey(skimage.data.hubble_deep_field()), 8, 150, 86, 80),
                (grey(skimage.data.rocket()), 232, 128, 84, 104), (grey(skimage.data.immunohistochemistry()), 104, 168, 60, 60)]
    for img, x, y, w, h in hangings:
        wall[y - 3:y + h + 3, x - 3:x + w + 3] = 25  # a dark frame
        wall[y:y + h, x:x + w] = fit(img, w, h)
    return wall


HOPPER = grey(np.asarray(Image.open(matplotlib.cbook.get_sample_data("grace_hopper.jpg"))))
# her pupils in the 512x600 original, measured by eye on a 2x enlargement
HOPPER_PUPILS = ((217.5, 190.0), (305.0, 187.5))
HOPPER_CROP = (120, 70, 410, 390)  # head and shoulders: left, top, right, bottom


def hang_portrait(wall, x, y, face_w):
    """Hangs Grace Hopper's portrait (cropped to her head) with its top-left at x, y, her face face_w px wide.
    Returns her eye midpoint and face width in frame pixels."""
    ipd = HOPPER_PUPILS[1][0] - HOPPER_PUPILS[0][0]
    scale = face_w * room.IPD_PER_FACE_W / ipd
    l, t, r, b = HOPPER_CROP
    w, h = round((r - l) * scale), round((b - t) * scale)
    print_ = np.asarray(Image.fromarray(HOPPER[t:b, l:r].astype(np.uint8)).resize((w, h), Image.BILINEAR), dtype=np.float32)
    wall[y - 4:y + h + 4, x - 4:x + w + 4] = 30
    wall[y:y + h, x:x + w] = print_
    mid = ((HOPPER_PUPILS[0][0] + HOPPER_PUPILS[1][0]) / 2 - l, (HOPPER_PUPILS[0][1] + HOPPER_PUPILS[1][1]) / 2 - t)
    return x + mid[0] * scale, y + mid[1] * scale, face_w


def head_cutout():
    """The astronaut cut out closer than make_replays' oval: its bright studio backdrop around her hair would give every
    visitor a plain halo, the very thing a busy room does not have. Bright pixels outside her face are dropped."""
    a = room.base.ASTRONAUT
    yy, xx = np.mgrid[0:a.shape[0], 0:a.shape[1]].astype(np.float32)

    def oval(cx, cy, ax, ay, edge):
        return np.clip((1 - np.sqrt(((xx - cx) / ax) ** 2 + ((yy - cy) / ay) ** 2)) / edge, 0, 1)
    backdrop = Image.fromarray((np.clip((a - 185) / 30, 0, 1) * 255).astype(np.uint8))
    backdrop = np.asarray(backdrop.filter(ImageFilter.MaxFilter(5)).filter(ImageFilter.GaussianBlur(2)), dtype=np.float32) / 255
    return oval(228, 122, 78, 108, 0.08) * np.maximum(oval(226, 112, 50, 68, 0.2), 1 - backdrop)


def lamp(cx, cy, spread, low):
    """Uneven light: one lamp at (cx, cy) in frame pixels, falling off to `low` of its brightness across the room."""
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    r2 = ((xx - cx) ** 2 + (yy - cy) ** 2) / (2 * spread ** 2)
    return low + (1.15 - low) * np.exp(-r2)


def camera(scene, light, rng):
    """What the webcam sends: the lamp's light, exposure flicker, sensor noise, encoded as JPEG (blocks and ringing)."""
    f = scene * light * (1 + rng.normal(0, 0.01)) + rng.normal(0, NOISE_SIGMA, scene.shape)
    buf = io.BytesIO()
    Image.fromarray(np.clip(f + 0.5, 0, 255).astype(np.uint8)).save(buf, "JPEG", quality=JPEG_QUALITY)
    return buf.getvalue()


def run(name, n, background, light, scene, rng):
    """scene(i, canvas) pastes the frame's visitors and returns the owner's (eye_x, eye_y, face_w) or None."""
    frames, truth = [], []
    for i in range(n):
        canvas = background.copy()
        truth.append(scene(i, canvas))
        frames.append(camera(canvas, light, rng))
    room.write(name, [], truth)  # the truth.csv (and an empty folder)
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
    for i, jpeg in enumerate(frames):
        with open(os.path.join(folder, "%04d.jpg" % i), "wb") as out:
            out.write(jpeg)


def main():
    rng = np.random.default_rng(20121)
    room.base.ALPHA = head_cutout()  # every visitor pasted below uses it
    site, wall = launch_site(), photo_wall()

    # a visitor walks across the launch site from near (90 px) on the left to far (18 px) on the right and back
    def walk(i):
        t = i / 119.0
        fw = 18 * 5 ** (0.5 + 0.5 * math.cos(2 * math.pi * t))
        ex = 60 + 200 * math.sin(math.pi * t)
        ey = 100 + 8 * (fw / 90) + 3 * math.sin(2 * math.pi * i / 16)  # nearer faces sit lower; the bob of a step
        return ex, ey, fw

    def busy_walk(i, c):
        ex, ey, fw = walk(i)
        room.face(c, ex, ey, fw)
        return ex, ey, fw
    run("busy_walk", 120, site, lamp(60, 40, 140, 0.45), busy_walk, rng)

    # a visitor steps into the middle of the photo wall and stands very still (sub-pixel sway) at 60 px
    sway = rng.normal(0, 0.25, size=(120, 2))

    def busy_still(i, c):
        ex = 160 - max(0, 12 - i) * 3 + sway[i, 0]
        ey = 110 + sway[i, 1]
        room.face(c, ex, ey, 60)
        return ex, ey, 60
    run("busy_still", 120, wall, lamp(250, 20, 160, 0.5), busy_still, rng)

    # a far visitor (24 px) for 1.3 s, gone for 1 s, back elsewhere and nearer (40 px)
    def busy_leave_return(i, c):
        if i < 40:
            ex, ey, fw = 90 + 0.5 * i, 100, 24
        elif i < 70:
            return None
        else:
            ex, ey, fw = 215 - 0.3 * (i - 70), 125, 40
        room.face(c, ex, ey, fw)
        return ex, ey, fw
    run("busy_leave_return", 120, site, lamp(280, 60, 150, 0.45), busy_leave_return, rng)

    # a printed portrait (face 64 px) hangs on the photo wall of an empty room for 3.3 s (once it is known not to move it
    # must stop owning the room); then a visitor (36 px) walks in and stands very still beside it
    framed = wall.copy()
    hang_portrait(framed, 196, 40, 64)

    def busy_portrait(i, c):
        if i < 100:
            return None
        ex = 30 + 1.5 * min(i - 100, 50) + sway[i - 60, 0]
        ey = 130 + sway[i - 60, 1]
        room.face(c, ex, ey, 36)
        return ex, ey, 36
    run("busy_portrait", 180, framed, lamp(120, 0, 170, 0.5), busy_portrait, rng)

    # a small far owner (20 px) is first; five visitors, slightly larger (22-24 px: not clearly larger, so no takeover),
    # stand or drift around them: the tiled detector must keep following the owner among the larger faces
    others = [(45, 70, 24), (120, 150, 23), (200, 60, 24), (270, 140, 22), (70, 190, 23)]

    def small_owner(i, c):
        ex, ey = 165 + 8 * math.sin(i / 15.0), 105
        room.face(c, ex, ey, 20)
        for k, (x, y, fw) in enumerate(others):
            if i >= 8 + 4 * k:
                room.face(c, x + 6 * math.sin(i / 11.0 + k), y + 2 * math.cos(i / 9.0 + k), fw, flip=k % 2 == 0, gain=0.85 + 0.06 * k)
        return ex, ey, 20
    run("busy_small_owner", 120, site, lamp(160, 30, 170, 0.55), small_owner, rng)


if __name__ == "__main__":
    main()
