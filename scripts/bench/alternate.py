#!/usr/bin/env python3
"""Alternating runs of whole command lines, for A/B timings of launcher flags and start-up (docs/performance.md).

  scripts/bench/alternate.py N 'LABEL=COMMAND' 'LABEL=COMMAND' ...

Each COMMAND runs once to warm up, then the commands take turns N times (A, B, A, B, ...) so load changes
hit all of them; prints the load average and, per label, the median and lowest wall and CPU seconds (user +
sys of the shell and its children). Exit codes are ignored, so a command that fails on purpose (e.g.
`./treps build /missing`, start-up alone) can be timed.
"""
import os
import statistics
import subprocess
import sys
import time


def timed(command):
    t0 = time.perf_counter()
    proc = subprocess.Popen(command, shell=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, _, usage = os.wait4(proc.pid, 0)
    return time.perf_counter() - t0, usage.ru_utime + usage.ru_stime


def main():
    if len(sys.argv) < 3 or not sys.argv[1].isdigit() or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    runs = int(sys.argv[1])
    commands = [a.split("=", 1) for a in sys.argv[2:]]
    for _, command in commands:
        timed(command)
    times = {label: [] for label, _ in commands}
    for _ in range(runs):
        for label, command in commands:
            times[label].append(timed(command))
    print("load " + " ".join(open("/proc/loadavg").read().split()[:3]))
    for label, ts in times.items():
        wall, cpu = sorted(t[0] for t in ts), sorted(t[1] for t in ts)
        print("%-14s wall median %.3f min %.3f | CPU median %.3f min %.3f (%d runs)"
              % (label, statistics.median(wall), wall[0], statistics.median(cpu), cpu[0], runs))


if __name__ == "__main__":
    main()
