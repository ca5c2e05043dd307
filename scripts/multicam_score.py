#!/usr/bin/env python3
"""Scores a fused `treps track` CSV against a multicam replay's truth.csv, as MulticamReplayTest counts: the frames of
the walk with the eye within 5 cm (split at the first triangulation), the frames where two cameras show the whole face
with the eye within 2 cm, and the median and 90th percentile of the eye's error; for a walk-up rendering (truth.csv's
on_arc column) also the arc's frames alone.
Usage: multicam_score.py FUSED_CSV TRUTH_CSV NAME"""
import csv
import math
import sys


def main(fused, truth, name):
    t = list(csv.DictReader(open(truth)))
    f = list(csv.DictReader(open(fused)))
    within5 = two = within2 = before = before_ok = 0
    cameras = sum(1 for k in t[0] if k.startswith("seen_"))
    triangulated = False
    errors = []
    arc = arc_ok = arc_two = arc_two_ok = 0
    for a, b in zip(t, f):
        eye = [float(a["eye_%s_m" % k]) for k in "xyz"]
        got = [float(b["eye_%s_m" % k]) for k in "xyz"]
        err = math.dist(eye, got)
        errors.append(err)
        triangulated |= b["triangulated"] == "1"
        within5 += err <= 0.05
        if not triangulated:
            before += 1
            before_ok += err <= 0.05
        seen_by_two = sum(int(a["seen_%d" % k]) for k in range(cameras)) >= 2
        if seen_by_two:
            two += 1
            within2 += err <= 0.02
        if a.get("on_arc", "1") == "1":
            arc += 1
            arc_ok += err <= 0.05
            arc_two += seen_by_two
            arc_two_ok += seen_by_two and err <= 0.02
    errors.sort()
    n = len(t)
    arc_only = "the whole walk" if arc == n else "%.0f%%, %d of %d" % (100.0 * arc_ok / arc, arc_two_ok, arc_two)
    print("| %s | %.0f%% | %d of %d | %d of %d | %d of %d | %.1f cm | %.1f cm | %s |" % (
        name, 100.0 * within5 / n, before_ok, before, within5 - before_ok, n - before, within2, two,
        100 * errors[n // 2], 100 * errors[int(0.9 * n)], arc_only))


if __name__ == "__main__":
    main(*sys.argv[1:4])
