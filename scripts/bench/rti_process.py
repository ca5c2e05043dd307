#!/usr/bin/env python3
"""Whole-process timings of `./treps rti` on the 1024x768 sample, as a user meets them (docs/performance.md, "RTI export").

Each run is one process: JVM start, reading and building samples/astronaut-strokes with the Standard chain, the 48
lights' diffuse images, the fit, the writing and the held-out PSNR report. The three exports alternate
(ptm, relight/ptm, relight/hsh, ptm, ...) so load changes hit all alike. Per export it prints every run's wall and CPU
seconds (user + sys of the process and its children), the largest resident set, and the worst held-out PSNR the
command reported; then the load average before and after. Output goes under target/bench/rti.

usage: scripts/bench/rti_process.py [--runs N] [--painting DIR]
"""
import argparse
import os
import re
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(ROOT, "target", "bench", "rti")
TREPS = os.path.join(ROOT, "treps")
EXPORTS = [("ptm", ["--format", "ptm"]),
           ("relight/ptm", ["--format", "relight", "--type", "ptm"]),
           ("relight/hsh", ["--format", "relight", "--type", "hsh"])]


def timed(cmd, log):
    """(wall s, CPU s, max RSS MB, stdout) of one run of cmd; fails loudly on an error. The launcher execs java, so
    the process waited for is the JVM itself and its rusage is the JVM's (plus the launcher's own few ms)."""
    t0 = time.perf_counter()
    with open(log, "wb") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=ROOT)
        _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    text = open(log, errors="replace").read()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit("failed (%s): %s\n%s" % (os.waitstatus_to_exitcode(status), " ".join(cmd), text))
    # ru_maxrss is in KB on Linux
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024, text


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--painting", default=os.path.join(ROOT, "samples", "astronaut-strokes"))
    args = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    print("load before: " + open("/proc/loadavg").read().strip(), flush=True)
    # a first run builds the jar if it is stale and warms the page cache; not counted
    subprocess.run([TREPS, "rti", args.painting, "--out", os.path.join(OUT, "warm"), "--format", "ptm"],
                   check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
    results = {name: [] for name, _ in EXPORTS}
    for _ in range(args.runs):
        for name, opts in EXPORTS:
            folder = os.path.join(OUT, name.replace("/", "-"))
            wall, cpu, rss, out = timed([TREPS, "rti", args.painting, "--out", folder, *opts], folder + ".log")
            psnr = [float(m) for m in re.findall(r"PSNR ([0-9.]+) dB", out)]
            results[name].append((wall, cpu, rss, min(psnr) if psnr else float("nan")))
    for name, runs in results.items():
        print("%-12s wall %s s | CPU %s s | max RSS %.0f MB | worst held-out PSNR %.1f dB" % (
            name, ", ".join("%.2f" % r[0] for r in runs), ", ".join("%.2f" % r[1] for r in runs),
            max(r[2] for r in runs), min(r[3] for r in runs)), flush=True)
    print("load after: " + open("/proc/loadavg").read().strip(), flush=True)


if __name__ == "__main__":
    main()
