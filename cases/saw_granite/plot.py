#!/usr/bin/env python3
"""Saw forces of the saw_granite runs against depth of cut, feed and rotation speed.

    plot.py [--runs out/saw_granite] [--png FILE]

Reads every finished run RUNS/<name>/ (with run.json; README.md has the commands). Takes the disc's
pose, feed and rotation from run.json; the depth of cut is cut_bed.py's SURFACE less the
lowest point the segments sweep. Prints per run, over the steady window (the second half
of the run):
  - Fh, Fv: mean horizontal force saw_fx (+x = along the feed) and vertical force saw_fz
    (+z = up) on the disc, and their magnitudes beside the study's 201.0 N and 138.5 N,
  - h_eq = v_f d / v_tip, the equivalent chip thickness (the study's: 2.5 um),
  - Es: specific energy, the saw_work gained over the window over the nominal cut
    volume of the window (segment thickness x depth x feed advance; README.md),
  - F_tip = Es b d v_f / v_tip at the study's feed: the tangential force the study's
    10 mm/s would need at this specific energy (README.md "Scaling"),
and, where runs differ only in feed, the forces extrapolated linearly to 10 mm/s.
"""
import argparse
import glob
import json
import math
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "plot"))
sys.path.insert(0, HERE)
from cut_series import dress, rows as series, smooth, save  # noqa: E402
from cut_bed import SURFACE  # noqa: E402

STUDY = {"Fv": 138.5, "Fh": 201.0, "feed": 0.010, "rate": 230.0}   # seed 004, section 4.4


def analyse(folder):
    with open(os.path.join(folder, "run.json")) as f:
        saw = json.load(f)["deck"]["tools"][0]
    rows = series(folder)
    t = np.array([float(r["time"]) for r in rows])
    fh = np.array([float(r["saw_fx"]) for r in rows])
    fv = np.array([float(r["saw_fz"]) for r in rows])
    work = np.array([float(r["saw_work"]) for r in rows])
    swept = math.hypot(0.5 * saw["diameter"] + saw["segment_height"], 0.5 * saw["segment_width"])
    depth = SURFACE - (saw["position"][2] - swept)
    feed, rate = saw["velocity"][0], abs(saw["rotation"]["rate"])
    width = saw["segment_thickness"] or saw["thickness"]
    v_tip = rate * swept
    win = t > t[-1] / 2
    k0, k1 = np.where(win)[0][[0, -1]]
    es = (work[k1] - work[k0]) / (width * depth * feed * (t[k1] - t[k0]))
    return dict(depth=depth, feed=feed, rate=rate, fh=fh[win].mean(), fv=fv[win].mean(), es=es,
                h_eq=feed * depth / v_tip, f_tip=es * width * depth * STUDY["feed"] / v_tip, t=t, fh_s=fh, fv_s=fv,
                broken=int(rows[-1]["bonds_broken"]), bonds=int(rows[-1]["bonds"]) + int(rows[-1]["bonds_broken"]) + int(rows[-1].get("bonds_removed", 0)),
                pass_time=2 * math.pi / rate / max(saw["segments"], 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/saw_granite")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    runs = []
    for s in sorted(glob.glob(os.path.join(a.runs, "*", "run.json"))):
        with open(s) as f:
            if not any(t.get("type") == "saw_disc" for t in json.load(f)["deck"].get("tools", [])):
                continue  # the bed's packing run
        r = analyse(os.path.dirname(s))
        r["name"] = os.path.basename(os.path.dirname(s))
        runs.append(r)
        print(f"{r['name']:10s} d {r['depth'] * 1e3:.1f} mm, feed {r['feed']:.3f} m/s, {r['rate']:.0f} rad/s "
              f"(h_eq {r['h_eq'] * 1e6:.0f} um): Fh {r['fh']:.1f} N, Fv {r['fv']:.1f} N "
              f"(study at 10 mm/s: |Fh| {STUDY['Fh']}, |Fv| {STUDY['Fv']} N); Es {r['es'] / 1e6:.0f} MPa; "
              f"F_tip at 10 mm/s {r['f_tip']:.2f} N; bonds broken {r['broken']} of {r['bonds']}")
    groups = {}
    for r in runs:
        groups.setdefault((round(r["depth"] * 1e4), r["rate"]), []).append(r)
    for g in groups.values():
        feeds = sorted({r["feed"] for r in g})
        if len(feeds) > 1:
            f = np.array([r["feed"] for r in g])
            for key in ("fh", "fv"):
                slope, icpt = np.polyfit(f, [r[key] for r in g], 1)
                print(f"d {g[0]['depth'] * 1e3:.1f} mm, {g[0]['rate']:.0f} rad/s: {key} = {icpt:.1f} + {slope:.1f} v_f; "
                      f"at the study's 10 mm/s {icpt + slope * STUDY['feed']:.1f} N")
    fig, (ax_t, ax_f, ax_p) = plt.subplots(3, 1, figsize=(7, 10))
    for r in runs:
        w = r["pass_time"]
        line = ax_t.plot(r["t"] * 1e3, smooth(list(r["t"]), list(r["fh_s"]), w), label=f"{r['name']}: Fh")
        ax_t.plot(r["t"] * 1e3, smooth(list(r["t"]), list(r["fv_s"]), w), "--", color=line[0].get_color(),
                  label=f"{r['name']}: Fv")
    for key, marker in (("fh", "o"), ("fv", "s")):
        ax_f.plot([r["feed"] for r in runs], [abs(r[key]) for r in runs], marker, label=f"|{key[0].upper()}{key[1]}|")
        ax_p.plot([r["h_eq"] * 1e6 for r in runs], [r["es"] / 1e6 for r in runs], "o")
    ax_f.axhline(STUDY["Fh"], color="C0", ls=":", label="study |Fh| (10 mm/s)")
    ax_f.axhline(STUDY["Fv"], color="C1", ls=":", label="study |Fv| (10 mm/s)")
    dress(ax_t, "time [ms]", "force on the disc [N] (mean over a segment pass)", legend=7)
    dress(ax_f, "feed [m/s]", "mean force, second half [N]")
    dress(ax_p, "equivalent chip thickness h_eq [um]", "specific energy [MPa]", legend=None)
    ax_t.set_title("saw_granite: 350 mm disc, 24 segments, granite (seed 004)", fontsize=10)
    save(fig, a.png or os.path.join(a.runs, "forces.png"))


if __name__ == "__main__":
    main()
