#!/usr/bin/env python3
"""Writes the several-camera replay (issue 24): one visitor walking a 150-degree arc in front of a 1.2 m screen,
seen by three virtual pinhole cameras at known poses, plus a second visitor whom only one camera sees.

Folder multicam_arc/: cam0/ (the centre camera on the screen's top edge, looking straight out: today's single
camera), cam1/ (the left one, turned 40 degrees to the left), cam2/ (the right one, turned 40 degrees to the right),
each 0000.jpg ... as busy_walk's (a real photograph behind, one lamp, sensor noise, a webcam's JPEG); rig.properties,
the cameras' poses and fields of view in the settings file's format (docs/head-tracking.md, "Several cameras");
truth.csv, one row per frame: frame, time_s, the first visitor's eye (the midpoint of the pupils) in metres in the
screen frame (x right as the visitor sees the screen, y up, z out of the screen towards the visitor), and per camera
k: seen_k (1 when the face lies wholly inside that camera's frame and is at least 18 px wide), u_k, v_k (its pixel
eye point, unmirrored), fw_k (its face width in px); then the second visitor's eye in metres and seen by which
cameras (second_present, second_x_m, ..., second_seen).

The geometry is the tracker's (org.treps.track.CameraPose): yaw turns a camera about the vertical towards +x, pitch
tips it up; its image right is the screen's -x at yaw 0 (it looks out at the visitor). Faces are pasted frontal at the
projected eye point and the size a 63 mm pupil spacing has at that depth along the camera's axis (the size the
tracker's DistanceEstimator assumes); an oblique camera would in truth see the face foreshortened and turned, which
this replay does not model. Photographs as in make_busy_replays.py (README.md has their licences).

`pip install scikit-image matplotlib`, then from this folder:  python3 make_multicam_replays.py   (seeded)
Options render the same walk other ways, into another folder (scripts/multicam-variants.sh):
--area-averaged (each pixel the average over its area, as a camera's sensor), --whole-head (a cut-out that keeps all
her hair), --five-cameras (a camera at each side of the screen besides, turned 55 degrees out), --walk-up (the visitor
first looks at the painting from 2 m in the room, where two cameras see them, for a second, then steps over to the
arc's start: 90 frames before the arc), --size WxH (another frame size, e.g. 640x360, the latency target's; the
backgrounds are fitted to it, the fields of view are horizontal), --seed N (other noise and bob), --out DIR.
"""
import argparse
import csv
import math
import os
import shutil

import numpy as np
from PIL import Image, ImageFilter
import skimage.data

import make_busy_replays as busy
import make_room_replays as room

W, H, FPS, N = 320, 240, 30, 210
IPD_M = 0.063
# (name, position m, yaw deg, pitch deg, horizontal field of view deg)
CAMERAS = [("cam0", (0.0, 0.36, 0.02), 0.0, -8.0, 60.0),
           ("cam1", (-0.45, 0.36, 0.02), -40.0, -8.0, 70.0),
           ("cam2", (0.45, 0.36, 0.02), 40.0, -8.0, 70.0)]
# --five-cameras adds one camera at each side of the screen, turned further out, so that the arc's ends are seen twice
SIDE_CAMERAS = [("cam3", (-0.62, 0.0, 0.02), -55.0, 0.0, 70.0),
                ("cam4", (0.62, 0.0, 0.02), 55.0, 0.0, 70.0)]
MIN_FACE_PX = 18


def basis(yaw, pitch):
    """The camera's forward, image-right and image-down unit vectors in the screen frame."""
    y, p = math.radians(yaw), math.radians(pitch)
    fwd = np.array([math.sin(y) * math.cos(p), math.sin(p), math.cos(y) * math.cos(p)])
    right = np.cross(fwd, [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    return fwd, right, np.cross(fwd, right)


def project(cam, eye):
    """(u, v, face width px, depth m) of an eye point seen by cam, or None behind it."""
    _, pos, yaw, pitch, fov = cam
    fwd, right, down = basis(yaw, pitch)
    d = np.asarray(eye) - np.asarray(pos)
    z = float(d @ fwd)
    if z <= 0.1:
        return None
    f = W / 2 / math.tan(math.radians(fov) / 2)
    face_w = f * IPD_M / (room.IPD_PER_FACE_W * z)
    return W / 2 + f * float(d @ right) / z, H / 2 + f * float(d @ down) / z, face_w, z


def inside(p):
    """Whether the whole face (cheek to cheek, brow to chin) lies in the frame and is large enough to be found."""
    if p is None:
        return False
    u, v, fw, _ = p
    return fw >= MIN_FACE_PX and 0.6 * fw < u < W - 0.6 * fw and 0.6 * fw < v < H - 0.9 * fw


def area_averaged_face(canvas, u, v, fw):
    """Pastes the visitor as a camera images them: each pixel the average of the light over its area (the portrait is
    area-averaged down to the face's scale, its cut-out with it, then placed to a sub-pixel). Sampling the 512 px
    portrait at single points, as the single-camera replays do, aliases a face of 20-46 px (KeypointScaleDump: the
    detector's eye spacing wobbles as much or more from look to look). Not the committed replay's way
    (docs/head-tracking.md, "The same walk rendered other ways")."""
    src, alpha = room.base.ASTRONAUT, room.base.ALPHA
    scale = room.scale_for(fw)
    h, w = src.shape
    nw, nh = max(2, round(w * scale)), max(2, round(h * scale))

    def shrink(a):
        return np.asarray(Image.fromarray(a.astype(np.float32), mode="F").resize((nw, nh), Image.BOX), dtype=np.float32)
    lit, cover = shrink(src * alpha), shrink(alpha)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    mx, my = room.base.EYE_MID
    # output pixel centre -> source position -> shrunk pixel index (pixel centres at +0.5)
    sx = (mx + (xx - u) / scale + 0.5) * (nw / w) - 0.5
    sy = (my + (yy - v) / scale + 0.5) * (nh / h) - 0.5
    a = room.base.sample(cover, sx, sy)
    canvas[:] = canvas * (1 - a) + room.base.sample(lit, sx, sy)


def whole_head_matte():
    """The astronaut's whole head, hair and turtleneck, without her studio backdrop: the backdrop is bright and grey,
    her hair and skin have colour, her clothes are dark. The busy replays' cut-out (the committed replay's) drops every
    bright pixel outside her face, and with them the light strands of her hair."""
    rgb = skimage.data.astronaut().astype(np.float32)
    chroma = rgb.max(2) - rgb.min(2)
    a = room.base.ASTRONAUT
    yy, xx = np.mgrid[0:a.shape[0], 0:a.shape[1]].astype(np.float32)
    def oval(cx, cy, ax, ay, edge):
        return np.clip((1 - np.sqrt(((xx - cx) / ax) ** 2 + ((yy - cy) / ay) ** 2)) / edge, 0, 1)
    blur = np.asarray(Image.fromarray(np.clip(chroma, 0, 255).astype(np.uint8)).filter(ImageFilter.GaussianBlur(2)), dtype=np.float32)
    m = np.clip((blur - 24) / 12, 0, 1)
    m = np.maximum(m, np.clip((110 - a) / 30, 0, 1))
    m = np.maximum(m, oval(226, 112, 50, 68, 0.2))
    img = Image.fromarray((m * 255).astype(np.uint8))
    img = img.filter(ImageFilter.MaxFilter(5)).filter(ImageFilter.MinFilter(5)).filter(ImageFilter.GaussianBlur(1))
    return oval(228, 122, 82, 112, 0.08) * np.asarray(img, dtype=np.float32) / 255


def walker(i, rng_bob):
    """The first visitor: along the arc from 75 degrees left to 75 degrees right of the screen's normal, nearer
    (1.2 m) at the ends and in the middle, farther (2.0 m) where the cameras' fields overlap, with a step's bob."""
    t = i / (N - 1)
    th = math.radians(-75 + 150 * t)
    r = 1.2 + 0.8 * math.exp(-((abs(math.degrees(th)) - 30) / 18) ** 2)
    y = 0.08 + 0.015 * math.sin(2 * math.pi * i / 16) + rng_bob[i]
    return np.array([r * math.sin(th), y, r * math.cos(th)])


# --walk-up: before the arc the visitor looks at the painting from the room, where two cameras see them, for a second,
# then steps over to the arc's start at the wall
APPROACH_STAND, APPROACH_WALK = 30, 60
APPROACH_FRAMES = APPROACH_STAND + APPROACH_WALK
APPROACH_FROM = np.array([-0.85, 0.08, 2.0])


def approacher(i, rng_bob):
    """The walk-up: stands at APPROACH_FROM, swaying a little, then walks to the arc's first point (easing in and out),
    then the arc."""
    if i >= APPROACH_FRAMES:
        return walker(i - APPROACH_FRAMES, rng_bob)
    s = 0.5 - 0.5 * math.cos(math.pi * max(0, i - APPROACH_STAND) / APPROACH_WALK)
    p = APPROACH_FROM + np.array([0.02 * math.sin(i / 6.0), 0, 0.01 * math.cos(i / 8.0)])
    p = p + s * (walker(0, rng_bob) - p)
    bob = 0.015 * math.sin(2 * math.pi * i / 16) if i >= APPROACH_STAND else 0
    p[1] = 0.08 + bob + rng_bob[N + i]
    return p


def bystander(i):
    """The second visitor: stands to the right from frame 20 to 100, swaying; only the right camera sees them."""
    if not 20 <= i < 100:
        return None
    return np.array([1.3 + 0.08 * math.sin(i / 9.0), 0.1, 1.3 + 0.05 * math.cos(i / 7.0)])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--area-averaged", action="store_true")
    ap.add_argument("--whole-head", action="store_true")
    ap.add_argument("--five-cameras", action="store_true")
    ap.add_argument("--walk-up", action="store_true")
    ap.add_argument("--size", default="320x240", help="the cameras' frame size, WxH (the backgrounds are fitted to it)")
    ap.add_argument("--seed", type=int, default=20124)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "multicam_arc"))
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    global W, H
    W, H = (int(x) for x in args.size.split("x"))
    room.W, room.H, busy.W, busy.H = W, H, W, H
    sx, sy = W / 320, H / 240
    room.base.ALPHA = whole_head_matte() if args.whole_head else busy.head_cutout()
    paste = area_averaged_face if args.area_averaged else room.face
    global CAMERAS
    backgrounds = [busy.photo_wall(), busy.launch_site(), room.room()]
    lamps = [busy.lamp(250 * sx, 20 * sy, 160 * sx, 0.5), busy.lamp(60 * sx, 40 * sy, 140 * sx, 0.45),
             busy.lamp(160 * sx, 30 * sy, 170 * sx, 0.55)]
    if args.five_cameras:
        CAMERAS = CAMERAS + SIDE_CAMERAS
        backgrounds += [busy.photo_wall()[:, ::-1].copy(), busy.launch_site()[:, ::-1].copy()]
        lamps += [busy.lamp(80 * sx, 25 * sy, 150 * sx, 0.5), busy.lamp(240 * sx, 35 * sy, 160 * sx, 0.5)]
    bob = rng.normal(0, 0.002, size=N)
    if args.walk_up:
        bob = np.concatenate([bob, rng.normal(0, 0.002, size=APPROACH_FRAMES)])
    lead = APPROACH_FRAMES if args.walk_up else 0
    folder = args.out
    shutil.rmtree(folder, ignore_errors=True)
    for cam in CAMERAS:
        os.makedirs(os.path.join(folder, cam[0]))
    rows = []
    for i in range(N + lead):
        eye = approacher(i, bob) if args.walk_up else walker(i, bob)
        other = bystander(i - lead)
        row = [i, "%.4f" % (i / FPS), "%.4f" % eye[0], "%.4f" % eye[1], "%.4f" % eye[2]]
        other_seen = []
        for k, cam in enumerate(CAMERAS):
            canvas = backgrounds[k].copy()
            p = project(cam, eye)
            q = project(cam, other) if other is not None else None
            # the farther visitor is pasted first, so the nearer one hides them
            people = sorted([x for x in (p, q) if inside(x)], key=lambda x: -x[3])
            for u, v, fw, _ in people:
                paste(canvas, u, v, fw)
            if inside(q):
                other_seen.append(str(k))
            jpeg = busy.camera(canvas, lamps[k], rng)
            with open(os.path.join(folder, cam[0], "%04d.jpg" % i), "wb") as out:
                out.write(jpeg)
            row += [1, "%.2f" % p[0], "%.2f" % p[1], "%.2f" % p[2]] if inside(p) else [0, "", "", ""]
        if other is None:
            row += [0, "", "", "", ""]
        else:
            row += [1, "%.4f" % other[0], "%.4f" % other[1], "%.4f" % other[2], " ".join(other_seen)]
        if lead:
            row.append(int(i >= lead))
        rows.append(row)
    with open(os.path.join(folder, "truth.csv"), "w", newline="") as out:
        wr = csv.writer(out)
        head = ["frame", "time_s", "eye_x_m", "eye_y_m", "eye_z_m"]
        for k in range(len(CAMERAS)):
            head += ["seen_%d" % k, "u_%d" % k, "v_%d" % k, "fw_%d" % k]
        head += ["second_present", "second_x_m", "second_y_m", "second_z_m", "second_seen"]
        wr.writerow(head + (["on_arc"] if lead else []))
        wr.writerows(rows)
    with open(os.path.join(folder, "rig.properties"), "w") as out:
        out.write("# the cameras of make_multicam_replays.py, in the settings file's format (docs/head-tracking.md)\n")
        out.write("camera.mirror=false\ncameras.count=%d\n" % len(CAMERAS))
        for k, (_, (x, y, z), yaw, pitch, fov) in enumerate(CAMERAS):
            prefix = "camera" if k == 0 else "cameras.%d" % k
            if k == 0:
                out.write("camera.fovDegrees=%g\nscreen.cameraXM=%g\nscreen.cameraYM=%g\nscreen.cameraZM=%g\n"
                          "camera.yawDegrees=%g\ncamera.pitchDegrees=%g\n" % (fov, x, y, z, yaw, pitch))
            else:
                out.write("%s.fovDegrees=%g\n%s.xM=%g\n%s.yM=%g\n%s.zM=%g\n%s.yawDegrees=%g\n%s.pitchDegrees=%g\n"
                          % (prefix, fov, prefix, x, prefix, y, prefix, z, prefix, yaw, prefix, pitch))
        out.write("screen.widthM=1.2\n")


if __name__ == "__main__":
    main()
