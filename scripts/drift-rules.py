#!/usr/bin/env python3
"""Replays rules for "this face has moved" over the face tracks FaceTrackDump writes, to choose FacePicker's.

    mvn -o -q test -Dtest=FaceTrackDump -Dtreps.dump=true     # target/face-tracks/REPLAY.csv
    python3 scripts/drift-rules.py                             # needs numpy

For each rule: per replay, the share of frames with a visitor present that have an owner and the longest run of
frames owned by a wrong face (the picker's ownership rules re-implemented here, without the detector's feedback);
per track, the frame after its first at which it was first seen to move, and the highest drift significance a face
that is not the visitor reached (the portrait's margin).
"""
import csv, glob, math, os, sys
import numpy as np

MAX_JUMP, MAX_RATIO, LARGER, TAKE, GONE, GAP, FORGET = 0.75, 1.5, 1.25, 1.0, 0.5, 0.2, 2.0
FOLDER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "target", "face-tracks")


def load(path):
    frames = {}
    for r in csv.DictReader(open(path)):
        fr = frames.setdefault(int(r["frame"]), {"t": float(r["t"]), "present": r["present"] == "1",
                                                 "eye": (float(r["eye_x"]), float(r["eye_y"])), "fw": float(r["face_w"]), "faces": []})
        if r["x"]:
            x, y, w = float(r["x"]), float(r["y"]), float(r["w"])
            fr["faces"].append({"cx": x + w / 2, "cy": y + w / 2, "w": w})
    return [frames[k] for k in sorted(frames)]


def jump(a, b): return math.hypot(a["cx"] - b["cx"], a["cy"] - b["cy"])


def plausible(a, b):
    r = b["w"] / a["w"]
    return jump(a, b) <= MAX_JUMP * a["w"] and 1 / MAX_RATIO <= r <= MAX_RATIO


class FromFirstBox:
    """The rule before: 0.15 widths or 1.25 times the size from the first box."""
    def __init__(self, grace): self.grace = grace
    def significance(self, hist):
        a, b = hist[0][1], hist[-1][1]
        r = b["w"] / a["w"]
        return 9 if jump(a, b) > 0.15 * a["w"] or not 1 / 1.25 <= r <= 1.25 else 0
    def moved(self, hist): return self.significance(hist) > 4


class LineDrift:
    """BoxDrift: a line through the last `window` s of centre and log width, drift against the noise."""
    def __init__(self, grace, z=4.0, window=0.4, nmin=3, noise_px=0.5, noise_size=0.04):
        self.grace, self.z, self.window, self.nmin, self.noise_px, self.noise_size = grace, z, window, nmin, noise_px, noise_size
    def significance(self, hist):
        pts = [(t, c) for t, c in hist if hist[-1][0] - t <= self.window + 1e-9]
        if len(pts) < self.nmin: return 0
        t = np.array([p[0] for p in pts]); t -= t.mean(); stt = (t * t).sum()
        def slope(v): v = np.array(v); return (t * (v - v.mean())).sum() / stt
        centre = math.hypot(slope([p[1]["cx"] for p in pts]), slope([p[1]["cy"] for p in pts])) * math.sqrt(stt) / self.noise_px
        size = abs(slope([math.log(p[1]["w"]) for p in pts])) * math.sqrt(stt) / self.noise_size
        return max(centre, size)
    def moved(self, hist): return self.significance(hist) > self.z


class Track:
    def __init__(self, c, t, rule): self.hist, self.first, self.last, self.last_seen, self.moved, self.rule = [(t, c)], t, c, t, False, rule
    def seen(self, c, t):
        self.hist.append((t, c)); self.last, self.last_seen = c, t
        self.moved = self.moved or self.rule.moved(self.hist)
    def scenery(self, t): return not self.moved and t - self.first >= self.rule.grace - 1e-9


class Picker:
    def __init__(self, rule): self.rule, self.tracks, self.owner, self.owner_seen, self.ch = rule, [], None, 0, None
    def follow(self, cands, t):
        self.tracks = [k for k in self.tracks if t - k.last_seen <= FORGET]
        free, out = list(self.tracks), {}
        for c in sorted(cands, key=lambda c: -c["w"]):
            m = [k for k in free if plausible(k.last, c)]
            if m:
                k = min(m, key=lambda k: jump(k.last, c)); free.remove(k); k.seen(c, t)
            else:
                k = Track(c, t, self.rule); self.tracks.append(k)
            out[id(c)] = k
        return out
    def own(self, c, t): self.owner, self.owner_seen, self.ch = c, t, None; return c
    def pick(self, cands, t):
        tr = self.follow(cands, t)
        visitors = [c for c in cands if not tr[id(c)].scenery(t)]
        if self.owner is not None and t - self.owner_seen < GONE:
            mine = min([c for c in cands if plausible(self.owner, c)], key=lambda c: jump(self.owner, c), default=None)
            if mine is None or not tr[id(mine)].scenery(t): return self.keep(mine, visitors, tr, t)
            self.owner = None
        largest = max(visitors, key=lambda c: c["w"], default=None)
        return None if largest is None else self.own(largest, t)
    def keep(self, mine, visitors, tr, t):
        width = mine["w"] if mine else self.owner["w"]
        rival = max([c for c in visitors if c is not mine and c["w"] >= LARGER * width], key=lambda c: c["w"], default=None)
        if rival is None:
            if self.ch is not None and t - self.ch_seen > GAP: self.ch = None
        elif self.ch is not None and t - self.ch_seen <= GAP and plausible(self.ch, rival):
            self.ch, self.ch_seen = rival, t
            if t - self.ch_since >= TAKE - 1e-9 and tr[id(rival)].moved: return self.own(rival, t)
        else:
            self.ch, self.ch_since, self.ch_seen = rival, t, t
        if mine is None: return None
        self.owner, self.owner_seen = mine, t
        return mine


def on_truth(fr, c): return fr["present"] and jump(c, {"cx": fr["eye"][0], "cy": fr["eye"][1]}) <= 0.5 * fr["fw"]


def ownership(frames, rule):
    p, present, found, run, longest = Picker(rule), 0, 0, 0, 0
    for fr in frames:
        c = p.pick(fr["faces"], fr["t"])
        run = run + 1 if c is not None and not on_truth(fr, c) else 0
        longest = max(longest, run)
        if fr["present"]: present, found = present + 1, found + (c is not None)
    return found / present, longest * frames[1]["t"]


def tracks_of(frames, rule):
    """Each face's track (as the picker follows them): first frame, visitor or not, frame it was seen to move, highest significance."""
    out, live = [], []
    for i, fr in enumerate(frames):
        live = [k for k in live if fr["t"] - k["hist"][-1][0] <= FORGET]
        free = list(live)
        for c in sorted(fr["faces"], key=lambda c: -c["w"]):
            m = [k for k in free if plausible(k["hist"][-1][1], c)]
            if m:
                k = min(m, key=lambda k: jump(k["hist"][-1][1], c)); free.remove(k)
            else:
                k = {"born": i, "hist": [], "truth": 0, "n": 0, "moved": None, "top": 0}; live.append(k); out.append(k)
            k["hist"].append((fr["t"], c)); k["n"] += 1; k["truth"] += on_truth(fr, c)
            s = rule.significance(k["hist"]); k["top"] = max(k["top"], s)
            if k["moved"] is None and rule.moved(k["hist"]): k["moved"] = i - k["born"]
    return out


def main():
    rules = [("from the first box, scenery after 3 s (before)", FromFirstBox(3.0)),
             ("from the first box, owns nothing unmoved after 0.18 s", FromFirstBox(0.18)),
             ("line drift > 4 x noise, 0.18 s (chosen)", LineDrift(0.18)),
             ("line drift > 5 x noise, 0.18 s", LineDrift(0.18, z=5))]
    replays = sorted(glob.glob(os.path.join(FOLDER, "*.csv")))
    if not replays: sys.exit("no tracks in %s: run FaceTrackDump first (see the docstring)" % FOLDER)
    for label, rule in rules:
        print("==", label)
        for path in replays:
            frames = load(path)
            found, wrong = ownership(frames, rule)
            moves = ["%s from f%d: %s, top %.1f" % ("visitor" if k["truth"] * 2 > k["n"] else "other", k["born"],
                     "moved at +%d" % k["moved"] if k["moved"] is not None else "never moved", k["top"]) for k in tracks_of(frames, rule)]
            print("  %-18s found %3.0f%%, wrong owner %.2f s; %s" % (os.path.basename(path)[:-4], 100 * found, wrong, "; ".join(moves)))


if __name__ == "__main__":
    main()
