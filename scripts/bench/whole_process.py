#!/usr/bin/env python3
"""Whole-process timings of `treps build` against its peers, as a user meets them (docs/performance.md).

  stroke: `./treps build` of a generated 5,000-stroke 1024x768 painting (Standard chain, both maps)
          against scripts/bench/opencv_peer.py doing the same work with OpenCV.
  large:  `./treps build` of a 4096x4096 gray PNG (--chain simple --normal OUT.png) against
          `gegl -i IN -o OUT -- gegl:normal-map` on the same file (skipped without gegl).
  batch:  one `./treps build --out-dir` of 12 small paintings against 12 separate runs.

Runs alternate (treps, peer, treps, peer, ...) so load changes hit both; each line gives the median
wall and CPU (user + sys of the process and its children) over the runs, and the ratio of medians.
Inputs are generated once under target/bench (seeded, so every machine times the same files).

usage: scripts/bench/whole_process.py [--runs N] [--baseline OTHER_CHECKOUT] [stroke] [large] [batch]
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BENCH = os.path.join(ROOT, "target", "bench")
TREPS = os.path.join(ROOT, "treps")
PEER = os.path.join(ROOT, "scripts", "bench", "opencv_peer.py")


def timed(cmd):
    """(wall seconds, CPU seconds) of one run of cmd, its output discarded; fails loudly on an error."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=BENCH)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed (%s): %s\n%s" % (os.waitstatus_to_exitcode(status), " ".join(cmd), err))
    return wall, usage.ru_utime + usage.ru_stime


def compare(label, ours, peer, peer_name, runs):
    """Alternates the runs of treps (and of the --baseline checkout's, when given) with the peer's."""
    commands = [("treps", ours)]
    if BASELINE:
        commands.append(("baseline", [os.path.join(BASELINE, "treps"), *ours[1:]]))
    commands.append((peer_name, peer))
    for _, cmd in commands:
        timed(cmd)  # a first run builds the jar if needed and warms the page cache
    times = {name: [] for name, _ in commands}
    for _ in range(runs):
        for name, cmd in commands:
            times[name].append(timed(cmd))
    medians = {name: (statistics.median(t[0] for t in ts), statistics.median(t[1] for t in ts)) for name, ts in times.items()}
    pw, pc = medians[peer_name]
    parts = ["%s %.2f s wall %.2f s CPU" % (name, w, c) for name, (w, c) in medians.items()]
    ratios = ["%s/%s %.2f wall, %.2f CPU" % (name, peer_name, w / pw, c / pc) for name, (w, c) in medians.items() if name != peer_name]
    print("%-7s %s | %s (%d runs each, medians)" % (label, " | ".join(parts), "; ".join(ratios), runs), flush=True)


def treps(*args):
    return [TREPS, *args]


BASELINE = None


def ensure_stroke_painting():
    folder = os.path.join(BENCH, "p5000")
    if not os.path.isfile(os.path.join(folder, "painting.xml")):
        subprocess.run(treps("paint", os.path.join(ROOT, "samples/photos/astronaut.jpg"), folder,
                             "--width", "1024", "--strokes", "5000", "--seed", "1"), check=True, stdout=subprocess.DEVNULL)
    return folder


def ensure_large_image():
    import cv2
    import numpy as np
    path = os.path.join(BENCH, "gray4096.png")
    if not os.path.isfile(path):
        photo = cv2.imread(os.path.join(ROOT, "samples/photos/astronaut.jpg"), cv2.IMREAD_GRAYSCALE)
        big = cv2.resize(photo, (4096, 4096), interpolation=cv2.INTER_CUBIC).astype(np.float32)
        noise = np.random.default_rng(1).normal(0, 6, big.shape).astype(np.float32)
        cv2.imwrite(path, np.clip(big + noise, 0, 255).astype(np.uint8))
    return path


def ensure_small_paintings(count=12):
    folder = os.path.join(BENCH, "small")
    if len([d for d in os.listdir(folder)] if os.path.isdir(folder) else []) != count:
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        photos = ["astronaut.jpg", "chelsea.jpg", "coffee.jpg"]
        for i in range(count):
            subprocess.run(treps("paint", os.path.join(ROOT, "samples/photos", photos[i % 3]), os.path.join(folder, "p%02d" % i),
                                 "--width", "320", "--strokes", "400", "--seed", str(i + 1)), check=True, stdout=subprocess.DEVNULL)
    return folder, sorted(os.listdir(folder))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--baseline", help="another checkout (its ./treps) timed alongside, e.g. the commit before a change")
    ap.add_argument("which", nargs="*", default=["stroke", "large", "batch"])
    args = ap.parse_args()
    global BASELINE
    BASELINE = os.path.abspath(args.baseline) if args.baseline else None
    os.makedirs(BENCH, exist_ok=True)
    print("load before: " + open("/proc/loadavg").read().strip(), flush=True)
    if "stroke" in args.which:
        p = ensure_stroke_painting()
        compare("stroke", treps("build", p, "--height", "t_height.png", "--normal", "t_normal.png"),
                [sys.executable, PEER, p, "o_height.png", "o_normal.png"], "opencv-peer", args.runs)
    if "large" in args.which:
        if shutil.which("gegl") is None:
            print("large   skipped: gegl is not installed (apt-get install gegl)")
        else:
            img = ensure_large_image()
            compare("large", treps("build", img, "--chain", "simple", "--normal", "t_large_normal.png"),
                    ["gegl", "-i", img, "-o", "g_large_normal.png", "--", "gegl:normal-map"], "gegl", max(3, args.runs // 2))
    if "batch" in args.which:
        folder, names = ensure_small_paintings()
        paths = [os.path.join(folder, n) for n in names]
        loop = ["bash", "-c", 'for p in "$@"; do "%s" build "$p" --height "$(basename "$p")_h.png" --normal "$(basename "$p")_n.png" || exit 1; done' % TREPS, "x", *paths]
        compare("batch", treps("build", *paths, "--out-dir", "batch-out"), loop, "12 runs", max(3, args.runs // 2))
    print("load after: " + open("/proc/loadavg").read().strip(), flush=True)


if __name__ == "__main__":
    main()
