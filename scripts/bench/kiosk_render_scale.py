#!/usr/bin/env python3
"""Frames shown per second by the real kiosk at 1920x1080 under Xvfb, for each --render-scale (docs/performance.md).

Each run is `treps kiosk samples/astronaut-strokes --shader phong` (shadows and occlusion on, the true window with
parallax: the kiosk's defaults) with no camera, so the light sweeps and frames come one after another, the worst case
for the renderer. The frame rate is frames counted on screen: the status file's "frames" (frames put on the screen by
the scaled path, Java 3D's swapped frames on the on-screen path) over the measuring window, after a warm-up.
Scaled runs also log their scale and its SSIM against a full-size frame of the same view (--quality-after).

The machine may be shared: the modes run in turn, round after round (--rounds), so that a burst of other work falls on
all of them alike; each line of the summary is the median over the rounds, with the range.

With --latency N, it then runs the capture -> frame latency benchmark N times (EndToEndLatency 20 1920 1080 walk_across
scaled: the walk-across replay at 30 fps through the default tracker into a full-screen kiosk window with the automatic
scale) and prints its median, the scale of the moving visitor's frames and their SSIM, and the frames by scale.

usage: scripts/bench/kiosk_render_scale.py [--rounds N] [--warmup S] [--measure S] [--latency N] [MODE ...]   (modes: screen auto 1.0 0.7 ...)
Needs `mvn -o -q test-compile dependency:build-classpath -Dmdep.outputFile=target/cp.txt -Dmdep.includeScope=test` first.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SAMPLE = os.path.join(ROOT, "samples", "astronaut-strokes")


def status(path):
    """The status file's frames and time of writing, or None while there is none (it is replaced whole, never half)."""
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return None
    return s["frames"], time.time(), s["state"]


def wait_status(path, proc, pred, seconds):
    end = time.time() + seconds
    while time.time() < end:
        s = status(path)
        if s and pred(s):
            return s
        if proc.poll() is not None:
            sys.exit("the kiosk exited early (%s)" % proc.returncode)
        time.sleep(0.25)
    sys.exit("no status within %s s" % seconds)


def run(mode, warmup, measure, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    st = os.path.join(work, "status.json")
    cp = open(os.path.join(ROOT, "target", "cp.txt")).read().strip()
    java = os.path.join(os.environ.get("JAVA_HOME", "/usr"), "bin", "java")
    quality = warmup + measure - 3
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24", java, "-Xmx2g", "-Djava.awt.headless=false",
           "-Dtreps.state.dir=" + os.path.join(work, "state"), "-Dtreps.config.dir=" + os.path.join(work, "config"),
           "-XX:ErrorFile=" + os.path.join(work, "hs_err_pid%p.log"),
           "-cp", os.path.join(ROOT, "target", "classes") + ":" + cp, "org.treps.cli.Main", "kiosk", SAMPLE,
           "--shader", "phong", "--camera", "7", "--render-scale", mode, "--status-file", st, "--status-every", "1",
           "--exit-after", str(warmup + measure + 8)]
    if mode != "screen":
        cmd += ["--quality-after", str(quality)]
    env = dict(os.environ, OPENCV_LOG_LEVEL="ERROR", MALLOC_ARENA_MAX="2")
    proc = subprocess.Popen(cmd, cwd=work, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
    load0 = os.getloadavg()[0]
    wait_status(st, proc, lambda s: s[2] == "running", 60)
    time.sleep(warmup)
    f0, t0, _ = status(st)
    time.sleep(measure)
    f1, t1, _ = status(st)
    load1 = os.getloadavg()[0]
    proc.wait(timeout=60)
    log = open(os.path.join(work, "state", "kiosk.log")).read()
    m = re.search(r"render scale ([0-9.]+) \((\w+), \d+ frames shown\): SSIM ([0-9.]+)", log)
    # the status file is rewritten once a second: its counts are up to a second old at either end, alike
    fps = (f1 - f0) / (t1 - t0)
    print("%-6s %6.1f fps shown   scale %-5s SSIM %-7s load %.1f-%.1f   exit %d" % (
        mode, fps, m.group(1) if m else "-", m.group(3) if m else "-", load0, load1, proc.returncode), flush=True)
    return fps, (float(m.group(1)), float(m.group(3))) if m else None


def latency(seconds):
    """One EndToEndLatency run with the scaled kiosk window: (median ms, 95th ms, moving scale, its SSIM, frames line)."""
    cp = open(os.path.join(ROOT, "target", "cp.txt")).read().strip()
    java = os.path.join(os.environ.get("JAVA_HOME", "/usr"), "bin", "java")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1920x1080x24", java, "-Xmx2g", "-Djava.awt.headless=false",
           "-cp", ":".join([os.path.join(ROOT, "target", "test-classes"), os.path.join(ROOT, "target", "classes"), cp]),
           "org.treps.bench.track.EndToEndLatency", str(seconds), "1920", "1080", "walk_across", "scaled"]
    env = dict(os.environ, OPENCV_LOG_LEVEL="ERROR", MALLOC_ARENA_MAX="2")
    load0 = os.getloadavg()[0]
    out = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=seconds + 120).stdout
    load1 = os.getloadavg()[0]
    total = re.search(r"\| capture → rendered frame \| ([0-9.]+) \| ([0-9.]+) \|", out)
    q = re.search(r"quality while the visitor moves: scale ([0-9.]+), SSIM ([0-9.]+)", out)
    frames = re.search(r"frames by scale.*", out)
    rate = re.search(r"rendered frames \d+ \(([0-9.]+) /s\)", out)
    if not total:
        sys.exit("the latency benchmark printed no capture → frame line:\n" + out[-2000:])
    print("latency %6.1f ms median, %6.1f ms 95th   frames %s/s   moving scale %s SSIM %s   load %.1f-%.1f" % (
        float(total.group(1)), float(total.group(2)), rate.group(1) if rate else "-", q.group(1) if q else "-",
        q.group(2) if q else "-", load0, load1), flush=True)
    print("  " + (frames.group(0) if frames else "no frames line"), flush=True)
    drawn = re.search(r"events taken by a frame's work.*", out)
    print("  " + (drawn.group(0) if drawn else "no line on which frame drew each event"), flush=True)
    return float(total.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--warmup", type=float, default=6)
    ap.add_argument("--measure", type=float, default=10)
    ap.add_argument("--latency", type=int, default=0, help="latency runs after the frame-rate rounds")
    ap.add_argument("modes", nargs="*", default=["screen", "auto", "1.0", "0.8", "0.7", "0.6", "0.5", "0.4"])
    a = ap.parse_args()
    print("# %s, %d cores, load %s" % (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), os.cpu_count(),
                                      " ".join("%.1f" % x for x in os.getloadavg())), flush=True)
    results = {m: [] for m in a.modes}
    for _ in range(a.rounds):
        for mode in a.modes:
            results[mode].append(run(mode, a.warmup, a.measure, os.path.join(ROOT, "target", "bench", "kiosk-scale-" + mode)))
    print("# summary, medians of %d rounds (min-max); load now %s" % (a.rounds, " ".join("%.1f" % x for x in os.getloadavg())))
    print("| --render-scale | frames shown / s | scale at the check | SSIM vs full size |")
    print("|---|---|---|---|")
    for mode, rs in results.items():
        if not rs:
            continue
        fps = sorted(r[0] for r in rs)
        q = [r[1] for r in rs if r[1]]
        scales = sorted(x[0] for x in q)
        ssims = sorted(x[1] for x in q)
        print("| %s | %.1f (%.1f-%.1f) | %s | %s |" % (
            mode, statistics.median(fps), fps[0], fps[-1],
            " ".join("%.2f" % x for x in scales) or "-",
            ("%.4f (%.4f-%.4f)" % (statistics.median(ssims), ssims[0], ssims[-1])) if ssims else "-"))
    if a.latency:
        ms = sorted(latency(20) for _ in range(a.latency))
        print("# capture -> frame at 1920x1080, --render-scale auto: median of the runs' medians %.1f ms (%.1f-%.1f); load now %s" % (
            statistics.median(ms), ms[0], ms[-1], " ".join("%.1f" % x for x in os.getloadavg())))


if __name__ == "__main__":
    main()
