#!/usr/bin/env python3
"""Whole-process `treps mesh` against a native Garland-Heckbert mesher on the same 16-bit map and error
(docs/performance.md, "Meshes against a native peer").

The peer is fogleman/hmm (C++), given by the path of a binary you built yourself (this repo holds neither
its code nor a script that builds it). Both write a closed binary STL at E = 0.005 of the relief depth:
  treps mesh MAP --out t.stl                 (200 mm wide, 2 mm relief on a 2 mm base: the defaults)
  hmm MAP h.stl -z W/100 -e 0.005 -b 1       (the same relief depth, in pixels, and base, as a share of it)

  sample: the bundled sample's Standard-chain height map, 1024x768, written by `treps build --bits 16`
  bumps:  SmoothBumps (src/test/java/org/treps/bench/mesh), 4096x4096 broad bumps, written as a 16-bit PNG

Runs alternate (treps, [baseline,] peer, ...) so load changes hit all; each line gives the median wall and CPU
(user + sys of the process and its children) over the runs, the ratio of medians, and each side's triangles
(treps: top surface as it reports it; hmm: all, its base included, as it reports them). The load average is
printed before and after.

usage: scripts/bench/mesh_peer.py --peer PATH_TO_HMM [--runs N] [--baseline OTHER_CHECKOUT] [sample] [bumps]
"""
import argparse
import glob
import os
import re
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BENCH = os.path.join(ROOT, "target", "bench")
TREPS = os.path.join(ROOT, "treps")
ERROR = "0.005"


def timed(cmd):
    """(wall, CPU) of one run, its output discarded; CPU from wait4, so the JVM's every thread counts."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=BENCH)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed (%s): %s\n%s" % (os.waitstatus_to_exitcode(status), " ".join(cmd), err))
    return wall, usage.ru_utime + usage.ru_stime


def triangles(cmd, pattern):
    out = subprocess.run(cmd, cwd=BENCH, check=True, capture_output=True, text=True).stdout
    m = re.search(pattern, out)
    return m.group(1).replace(",", "") if m else "?"


def compare(label, treps_args, peer_cmd, runs):
    commands = [("treps", [TREPS, *treps_args])]
    if BASELINE:
        commands.append(("baseline", [os.path.join(BASELINE, "treps"), *treps_args]))
    commands.append(("hmm", peer_cmd))
    counts = {}
    for name, cmd in commands:  # a first run builds the jar if needed, warms the page cache and gives the counts
        counts[name] = triangles(cmd, r"triangles = (\d+)" if name == "hmm" else r"mesh: ([\d,]+) top triangles")
    times = {name: [] for name, _ in commands}
    for _ in range(runs):
        for name, cmd in commands:
            times[name].append(timed(cmd))
    medians = {name: (statistics.median(t[0] for t in ts), statistics.median(t[1] for t in ts)) for name, ts in times.items()}
    pw, pc = medians["hmm"]
    parts = ["%s %.2f s wall %.2f s CPU (%s triangles)" % (n, w, c, counts[n]) for n, (w, c) in medians.items()]
    ratios = ["%s/hmm %.2f wall, %.2f CPU" % (n, w / pw, c / pc) for n, (w, c) in medians.items() if n != "hmm"]
    print("%-6s %s | %s (%d runs each, medians)" % (label, " | ".join(parts), "; ".join(ratios), runs), flush=True)
    for name, ts in times.items():
        print("       %s walls %s, CPU %s" % (name, " ".join("%.2f" % t[0] for t in ts), " ".join("%.2f" % t[1] for t in ts)), flush=True)


def ensure_sample_map():
    path = os.path.join(BENCH, "sample16.png")
    if not os.path.isfile(path):
        subprocess.run([TREPS, "build", os.path.join(ROOT, "samples/astronaut-strokes"), "--height", path, "--bits", "16"],
                       check=True, stdout=subprocess.DEVNULL)
    return path


def ensure_bumps_map():
    path = os.path.join(BENCH, "bumps4096.png")
    if not os.path.isfile(path):
        classes = os.path.join(ROOT, "target", "test-classes", "org", "treps", "bench", "mesh", "SmoothBumps.class")
        if not os.path.isfile(classes):
            subprocess.run(["mvn", "-q", "-B", "test-compile"], cwd=ROOT, check=True)
        cp = os.pathsep.join([os.path.join(ROOT, "target", "classes"), os.path.join(ROOT, "target", "test-classes"),
                              *glob.glob(os.path.join(ROOT, "target", "lib", "*.jar"))])
        subprocess.run(["java", "-cp", cp, "org.treps.bench.mesh.SmoothBumps", path, "4096"], check=True)
    return path


def size_of(png):
    with open(png, "rb") as f:
        head = f.read(24)
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--peer", required=True, help="path of an hmm binary (github.com/fogleman/hmm, built by you)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--baseline", help="another checkout (its ./treps) timed alongside, e.g. the commit before a change")
    ap.add_argument("which", nargs="*", default=["sample", "bumps"])
    args = ap.parse_args()
    global BASELINE
    BASELINE = os.path.abspath(args.baseline) if args.baseline else None
    os.makedirs(BENCH, exist_ok=True)
    print("load before: " + open("/proc/loadavg").read().strip(), flush=True)
    for which in args.which:
        png = ensure_sample_map() if which == "sample" else ensure_bumps_map()
        w, _ = size_of(png)
        peer = [os.path.abspath(args.peer), png, "h.stl", "-z", "%g" % (w / 100), "-e", ERROR, "-b", "1"]
        compare(which, ["mesh", png, "--out", "t.stl", "--error", ERROR], peer, args.runs)
    print("load after: " + open("/proc/loadavg").read().strip(), flush=True)


BASELINE = None

if __name__ == "__main__":
    main()
