"""Slope of FLC-RT's turn command v_r - v_l along theta_rt, from the surface
CSVs of `fzl plot --surface --csv --cells 120 --out DIR/NAME` for NAME in
type1, it2, fou2 (README.md, "Does type-2 help?"); usage: surface_slopes.py DIR: the
largest and mean |d(v_r - v_l)/d theta| near the set point (|theta| < 0.3 rad)
and over the whole theta range, at three distances. Wu 2012 predicts a
flatter IT2 surface near the set point."""
import csv
import sys

DIR = sys.argv[1]

def load(name):
    r = {}
    for out in ["v_r", "v_l"]:
        path = f"{DIR}/{name}/flc_rt_{out}_surface.csv"
        for row in csv.DictReader(open(path)):
            r.setdefault((float(row["d_rt"]), float(row["theta_rt"])), {})[out] = float(row[out])
    return r

def slopes(r, d, ts, lo, hi):
    pts = [t for t in ts if lo <= t <= hi]
    w = [r[(d, t)]["v_r"] - r[(d, t)]["v_l"] for t in pts]
    s = [abs(b - a) / (tb - ta) for a, b, ta, tb in zip(w, w[1:], pts, pts[1:])]
    return max(s), sum(s) / len(s)

for name in ["type1", "it2", "fou2"]:
    r = load(name)
    ds = sorted({k[0] for k in r})
    ts = sorted({k[1] for k in r})
    for target in [0.6, 1.0, 3.0]:
        d = min(ds, key=lambda x: abs(x - target))
        near = slopes(r, d, ts, -0.3, 0.3)
        whole = slopes(r, d, ts, -4.0, 4.0)
        print(f"{name:6} d_rt={d:.3f}  |theta|<0.3: max {near[0]:.3f} mean {near[1]:.3f}"
              f"   all theta: max {whole[0]:.3f} mean {whole[1]:.3f}  (m/s per rad)")
