#!/usr/bin/env python3
"""Writes the gallery-room replays (issue 11): visitors 1-4 m from a 60-degree webcam at 320x240.

Same format as make_replays.py (whose face warping this reuses): a folder of 8-bit grey PNG frames and
truth.csv with frame, time_s, present, eye_x, eye_y, face_w, distance_m. eye_x, eye_y is the true
midpoint between the pupils of the visitor who should own the view (unmirrored pixels); distance_m is
that visitor's eye distance from the camera: an interpupillary distance of 63 mm seen by a pinhole
camera of 60 degrees horizontal field of view (the default camera setting), so faces of 18-45 px
(cheek to cheek) stand about 2.2-0.9 m away.

Run from this folder:  python3 make_room_replays.py   (deterministic: every random source is seeded)
"""
import csv
import math
import os
import shutil

import numpy as np
from PIL import Image
import skimage.data

import make_replays as base

W, H, FPS = 320, 240, 30
FOCAL_PX = (W / 2) / math.tan(math.radians(60) / 2)
IPD_M = 0.063
IPD_PER_FACE_W = (base.RIGHT_PUPIL[0] - base.LEFT_PUPIL[0]) / base.FACE_WIDTH


def distance_m(face_w):
    return FOCAL_PX * IPD_M / (IPD_PER_FACE_W * face_w)


def scale_for(face_w):
    return face_w / base.FACE_WIDTH


def room():
    """A busy wall: brick below, gravel above, a dark door frame: edges everywhere a cascade could latch on to."""
    brick = np.asarray(Image.fromarray(skimage.data.brick()).resize((W, H), Image.BILINEAR), dtype=np.float32)
    gravel = np.asarray(Image.fromarray(skimage.data.gravel()).resize((W, H), Image.BILINEAR), dtype=np.float32)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    wall = np.where(yy < 0.55 * H, 0.55 * gravel + 60, 0.6 * brick + 40)
    door = (xx > 250) & (xx < 300) & (yy > 40)
    wall[door] = wall[door] * 0.35 + 10
    return wall


def face(canvas, eye_x, eye_y, face_w, flip=False, gain=1.0):
    """Pastes a visitor; flip and gain make another person of the same portrait (a crowd of one model)."""
    layer = np.zeros_like(canvas)
    weight = np.zeros_like(canvas)
    base.paste_face(layer, eye_x, eye_y, scale_for(face_w), 0.0)
    # the alpha is recovered by pasting onto white as well
    white = np.full_like(canvas, 255.0)
    base.paste_face(white, eye_x, eye_y, scale_for(face_w), 0.0)
    alpha = 1 - (white - layer) / 255.0
    person = np.where(alpha > 1e-3, layer / np.maximum(alpha, 1e-3), 0)
    if flip:
        # mirror the person about their own eye column
        shift = int(round(2 * eye_x)) - (W - 1)
        person = np.roll(person[:, ::-1], shift, axis=1)
        alpha = np.roll(alpha[:, ::-1], shift, axis=1)
    canvas[:] = canvas * (1 - alpha) + np.clip(person * gain, 0, 255) * alpha


def write(name, frames, truth):
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    for i, f in enumerate(frames):
        Image.fromarray(np.clip(f + 0.5, 0, 255).astype(np.uint8)).save(os.path.join(folder, "%04d.png" % i), optimize=True)
    with open(os.path.join(folder, "truth.csv"), "w", newline="") as out:
        wr = csv.writer(out)
        wr.writerow(["frame", "time_s", "present", "eye_x", "eye_y", "face_w", "distance_m"])
        for i, t in enumerate(truth):
            if t is None:
                wr.writerow([i, "%.4f" % (i / FPS), 0, "0.00", "0.00", "0.00", "0.000"])
            else:
                ex, ey, fw = t
                wr.writerow([i, "%.4f" % (i / FPS), 1, "%.2f" % ex, "%.2f" % ey, "%.2f" % fw, "%.3f" % distance_m(fw)])


def run(name, n, scene, rng):
    """scene(i, canvas) pastes the frame's people and returns the owner's (eye_x, eye_y, face_w) or None."""
    wall = room()
    frames, truth = [], []
    for i in range(n):
        canvas = wall + rng.normal(0, 1.5)  # exposure flicker
        truth.append(scene(i, canvas))
        frames.append(canvas)
    write(name, frames, truth)


def main():
    rng = np.random.default_rng(20111)

    # a visitor walks across the room and back, nearer and farther: faces 45 px down to 18 px and up again
    def walk_across(i, c):
        t = i / 44.0
        fw = 18 + 27 * (0.5 + 0.5 * math.cos(2 * math.pi * t))
        ex = 40 + 240 * t
        ey = 95 + 4 * math.sin(2 * math.pi * i / 15)  # the bob of a step
        face(c, ex, ey, fw)
        return ex, ey, fw
    run("walk_across", 45, walk_across, rng)

    # a visitor walks towards the camera: the face grows threefold (20 -> 60 px), the distance falls threefold
    def approach(i, c):
        t = i / 44.0
        fw = 20 * 3 ** t
        ex, ey = 150 + 20 * t, 100 + 15 * t
        face(c, ex, ey, fw)
        return ex, ey, fw
    run("approach", 45, approach, rng)

    # the owner stands still; a passer-by close to the camera crosses in front below them for 0.5 s
    # (clearly larger, but not for long enough), and a small face watches from the far corner all the time
    def crowd(i, c):
        face(c, 285, 30, 18, flip=True, gain=0.8)
        ex, ey = 130 + 3 * math.sin(i / 7.0), 85
        face(c, ex, ey, 30)
        if 10 <= i < 25:
            face(c, -30 + 26 * (i - 10), 175, 60, flip=True, gain=1.1)
        return ex, ey, 30
    run("crowd", 45, crowd, rng)

    # the owner steps in over 0.2 s and stands at 30 px; at frame 10 a second visitor steps in nearer (48 px, from the right over 0.2 s: a face
    # that never moved is not known to be a visitor and cannot take the view) and stays: after 1 s of being clearly
    # larger they take the view (the truth switches to them at frame 40)
    def handover(i, c):
        ax = 90 + 4 * max(0, 6 - i)
        face(c, ax, 90, 30)
        if i >= 10:
            face(c, 225 + 4 * max(0, 16 - i), 120, 48, flip=True)
        return (225, 120, 48) if i >= 40 else (ax, 90, 30)
    run("handover", 55, handover, rng)

    # a far visitor for 0.7 s, gone for 0.7 s (longer than the 0.5 s an owner keeps the view), back elsewhere, stepping
    # in over 0.2 s (a face that appears and never moves is a portrait uncovered, which owns nothing after 0.2 s)
    def leave_return(i, c):
        if i < 20:
            ex, ey, fw = 100 + i, 90, 22
        elif i < 40:
            return None
        else:
            ex, ey, fw = 220 + 4 * max(0, 46 - i), 110, 34
        face(c, ex, ey, fw)
        return ex, ey, fw
    run("leave_return", 60, leave_return, rng)


if __name__ == "__main__":
    main()
