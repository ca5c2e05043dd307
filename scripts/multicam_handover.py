#!/usr/bin/env python3
"""How long each camera takes to join in when the visitor walks into its field: for every run of frames in which
truth.csv says camera k shows the whole face (`seen_k`) while another camera shows it too, the frames from the run's
first to the first fused frame whose `cameras` include k, and the eye's error in the run's first frames (the first two-
camera frames of a hand-over); then the largest hand-over jump as MulticamReplayTest counts it (how much more the eye
moved than the visitor between two frames where the cameras that saw them changed). Usage: multicam_handover.py FUSED_CSV TRUTH_CSV NAME"""
import csv
import math
import sys


def main(fused, truth, name):
    t = list(csv.DictReader(open(truth)))
    f = list(csv.DictReader(open(fused)))
    cameras = sum(1 for k in t[0] if k.startswith("seen_"))
    seen = [[a["seen_%d" % k] == "1" for k in range(cameras)] for a in t]
    used = [set(int(c) for c in b["cameras"].split()) for b in f]
    err = [math.dist([float(a["eye_%s_m" % x]) for x in "xyz"], [float(b["eye_%s_m" % x]) for x in "xyz"]) for a, b in zip(t, f)]
    rows = []
    for k in range(cameras):
        for i in range(1, len(t)):
            if not seen[i][k] or seen[i - 1][k]: continue
            if not any(seen[i][j] for j in range(cameras) if j != k): continue
            end = i
            while end < len(t) and seen[end][k]: end += 1
            joined = next((j for j in range(i, end) if k in used[j]), None)
            delay = "never" if joined is None else str(joined - i)
            first = " ".join("%.1f" % (100 * err[j]) for j in range(i, min(end, i + 6)))
            rows.append("| %s | camera %d from frame %d (%d frames) | %s | %s |" % (name, k, i, end - i, delay, first))
    jump, at = 0.0, -1
    for i in range(1, len(f)):
        a, b = f[i - 1], f[i]
        if a["detected"] != "1" or b["detected"] != "1" or a["cameras"] == b["cameras"]: continue
        moved = [float(b["eye_%s_m" % x]) - float(a["eye_%s_m" % x]) for x in "xyz"]
        truly = [float(t[i]["eye_%s_m" % x]) - float(t[i - 1]["eye_%s_m" % x]) for x in "xyz"]
        d = math.dist(moved, truly)
        if d > jump: jump, at = d, i
    rows.append("| %s | largest jump at a hand-over | %.1f cm (frame %d) | |" % (name, 100 * jump, at))
    print("\n".join(rows))


if __name__ == "__main__":
    main(*sys.argv[1:4])
