#!/usr/bin/env python3
"""`treps capture` against a plain numpy least-squares peer of the same fit, whole process, side by side.

    python3 scripts/bench/capture_bench.py [--photos 24] [--size 2048x1536] [--runs 3] [--heap 2g] [--skip-peer]

Makes the photos once (target/bench-capture/WxH-N: a synthetic relief under N lights at 15..65 degrees, Lambertian,
8-bit sRGB PNGs and an LP file), then alternates `./treps capture LP --normal --height --albedo` and the peer
(`python3 this --peer LP`): read and linearise the photos, one least-squares solve of all pixels' luminance,
albedo per channel, Frankot-Chellappa by scipy's DCT, the same three PNGs written: 8 bits a sample with --bits 8,
the default, as PIL writes RGB in 8 bits only; with --bits 16 treps writes 16-bit maps and the peer a 16-bit height). Prints the wall time of each
run and the medians. docs/performance.md, "Capture", records what it printed.
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def lights(n):
    rings = max(1, n // 4)
    out = []
    for r in range(rings):
        elev = 15 + (50 * r / (rings - 1) if rings > 1 else 25)
        for k in range(4):
            az = math.radians(90 * k + 37 * r + 10)
            e = math.radians(elev)
            out.append((math.cos(e) * math.cos(az), math.cos(e) * math.sin(az), math.sin(e)))
    return out[:n]


def srgb(v):
    v = np.clip(v, 0, 1)
    return np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)


def linear(v):
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def make(folder, n, w, h):
    lp = os.path.join(folder, "lights.lp")
    if os.path.exists(lp):
        return lp
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(1)
    y, x = np.mgrid[0:h, 0:w].astype(np.float32)
    z = np.zeros((h, w), np.float32)
    for _ in range(60):   # dabs of paint: bumps 20..120 pixels wide
        cx, cy, s, a = rng.uniform(0, w), rng.uniform(0, h), rng.uniform(20, 120), rng.uniform(5, 30)
        z += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * s * s))
    gy, gx = np.gradient(z)
    nrm = np.stack([-gx, gy, np.ones_like(z)], 2)      # y up: rows go down
    nrm /= np.linalg.norm(nrm, axis=2, keepdims=True)
    alb = np.stack([0.3 + 0.4 * x / w, 0.3 + 0.3 * y / h, 0.6 - 0.3 * x / w], 2).astype(np.float32)
    lines = []
    for k, l in enumerate(lights(n)):
        s = np.clip(nrm @ np.array(l, np.float32), 0, None)
        img = (srgb(alb * s[:, :, None]) * 255 + 0.5).astype(np.uint8)
        name = "%02d.png" % k
        Image.fromarray(img).save(os.path.join(folder, name), compress_level=1)
        lines.append("%s %.6f %.6f %.6f" % (name, *l))
    with open(lp, "w") as f:
        f.write("%d\n%s\n" % (n, "\n".join(lines)))
    return lp


def peer(lp, out, bits):
    """The plain numpy fit: every photo held, one least-squares solve, no robustness."""
    from scipy.fft import dctn, idctn
    folder = os.path.dirname(lp)
    rows = [l.split() for l in open(lp).read().split("\n")[1:] if l.strip()]
    L = np.array([[float(v) for v in r[1:]] for r in rows], np.float32)
    lut = linear(np.arange(256) / 255.0).astype(np.float32)
    photos = [lut[np.asarray(Image.open(os.path.join(folder, r[0])).convert("RGB"))] for r in rows]
    h, w, _ = photos[0].shape
    I = np.stack(photos, 0)                                          # k, h, w, 3
    lum = (I @ np.array([0.2126, 0.7152, 0.0722], np.float32)).reshape(len(rows), -1)
    G = np.linalg.lstsq(L, lum, rcond=None)[0]                       # 3, h*w
    rho = np.linalg.norm(G, axis=0) + 1e-9
    N = (G / rho).T.reshape(h, w, 3)
    S = np.clip(L @ (G / rho), 0, None)                              # k, h*w
    alb = np.einsum("kp,kpc->pc", S, I.reshape(len(rows), -1, 3)) / (np.sum(S * S, 0)[:, None] + 1e-9)
    nz = np.maximum(N[:, :, 2], 0.1)
    p, q = -N[:, :, 0] / nz, N[:, :, 1] / nz
    f = np.zeros((h, w), np.float64)
    f[:, :-1] -= 0.5 * (p[:, :-1] + p[:, 1:]); f[:, 1:] += 0.5 * (p[:, 1:] + p[:, :-1])
    f[:-1, :] -= 0.5 * (q[:-1, :] + q[1:, :]); f[1:, :] += 0.5 * (q[1:, :] + q[:-1, :])
    F = dctn(f, type=2)
    d = (2 - 2 * np.cos(np.pi * np.arange(w) / w))[None, :] + (2 - 2 * np.cos(np.pi * np.arange(h) / h))[:, None]
    d[0, 0] = 1
    F /= d
    F[0, 0] = 0
    z = idctn(F, type=2)
    z = (z - z.min()) / (z.max() - z.min())
    Image.fromarray(((N + 1) / 2 * 255 + 0.5).astype(np.uint8)).save(os.path.join(out, "n.png"))
    if bits == 16:
        Image.fromarray((z * 65535 + 0.5).astype(np.uint16)).save(os.path.join(out, "h.png"))
    else:
        Image.fromarray((z * 255 + 0.5).astype(np.uint8)).save(os.path.join(out, "h.png"))
    Image.fromarray((srgb(alb.reshape(h, w, 3)) * 255 + 0.5).astype(np.uint8)).save(os.path.join(out, "a.png"))


def timed(cmd, env=None):
    t = time.perf_counter()
    r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), r.stdout))
    return dt, r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--photos", type=int, default=24)
    ap.add_argument("--size", default="2048x1536")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--heap", default="2g")
    ap.add_argument("--skip-peer", action="store_true")
    ap.add_argument("--no-warmup", action="store_true", help="skip the untimed first run (the jar is already built)")
    ap.add_argument("--bits", default="8", help="of every map both write (8: the peer writes what PIL writes fast)")
    ap.add_argument("--peer")
    a = ap.parse_args()
    if a.peer:
        out = os.path.join(os.path.dirname(a.peer), "peer-out")
        os.makedirs(out, exist_ok=True)
        peer(a.peer, out, int(a.bits))
        return
    w, h = map(int, a.size.split("x"))
    folder = os.path.join(ROOT, "target", "bench-capture", "%dx%d-%d" % (w, h, a.photos))
    lp = make(folder, a.photos, w, h)
    out = os.path.join(folder, "treps-out")
    env = dict(os.environ, TREPS_HEAP=a.heap)
    treps = [os.path.join(ROOT, "treps"), "capture", lp, "--normal", os.path.join(out, "n.png"), "--height", os.path.join(out, "h.png"),
             "--albedo", os.path.join(out, "a.png"), "--bits", a.bits]
    if not a.no_warmup:
        timed(treps, env)   # the launcher's jar and start-up cache are made once, outside the timing
    tt, pt = [], []
    for _ in range(a.runs):
        dt, log = timed(["/usr/bin/time", "-f", "maxrss %M KB"] + treps, env)
        tt.append(dt)
        print("treps %.2f s | %s" % (dt, " | ".join(l for l in log.splitlines() if l.startswith(("fit", "maxrss", a.size.split("x")[0]) ) or "photos of" in l)))
        if not a.skip_peer:
            dt, log = timed(["/usr/bin/time", "-f", "maxrss %M KB", sys.executable, os.path.abspath(__file__), "--peer", lp, "--bits", a.bits])
            pt.append(dt)
            print("numpy %.2f s | %s" % (dt, log.strip().splitlines()[-1]))
    print("median: treps %.2f s%s" % (statistics.median(tt), "" if a.skip_peer else ", numpy peer %.2f s, ratio %.2f" % (
        statistics.median(pt), statistics.median(tt) / statistics.median(pt))))
    with open("/proc/loadavg") as f:
        print("load:", f.read().strip())


if __name__ == "__main__":
    main()
