#!/usr/bin/env python3
"""Blade forces, damage and crushed zone of the rock_linear_cut runs (dry and wet).

    plot.py [--runs out/rock_linear_cut] [--png FILE] [--cut-line Z]

Reads RUNS/dry and RUNS/<depth>m (whichever exist; README.md has the commands). Plots the
horizontal force -F_x against travel (1 mm means), the mean -F_x over the second half of
the travel against water depth, and the damage (broken / initial bonds) against travel.
Prints per run: the mean -F_x (against the motion) and F_z (up) over the second half, the pore water's part, the
lowest pore pressure and cavitated volume, the final damage, the bed surface and the
cut depth, and the crushed zone (README.md "Crushed zone" defines it):
  - below_cut: bonds broken below the cutting line (the edge's path), per mm of travel,
  - depth95: the depth below the cutting line above which 95% of those breaks lie,
both over the cracks whose x lies in the second half of the travel.
"""
import argparse
import glob
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot"))
from cut_series import breaks_below, dress, rows as series, smooth, save, solid_layers  # noqa: E402

EDGE_Z = 0.014  # the blade edge's height in case.yaml [m]: the cutting line


def bed_surface(folder):
    """Height of the settled bed's surface: where the solid fraction of 1 mm layers
    (by particle centres) falls below half of the bed's bulk value (below 20 mm)."""
    lower, layer, _ = solid_layers(os.path.join(folder, "bed.h5"), 1e-3)
    bulk = layer[(lower > 0.005) & (lower < 0.02)].mean()
    above = np.where((lower > 0.02) & (layer < 0.5 * bulk))[0]
    return lower[above[0]] if len(above) else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/rock_linear_cut")
    ap.add_argument("--png", default=None)
    ap.add_argument("--cut-line", type=float, default=EDGE_Z, help="height of the blade edge [m]")
    a = ap.parse_args()
    runs = []
    if os.path.exists(os.path.join(a.runs, "dry", "series.csv")):
        runs.append(("dry", "dry", None))
    for folder in glob.glob(os.path.join(a.runs, "*m")):
        name = os.path.basename(folder)
        if os.path.exists(os.path.join(folder, "series.csv")) and name[:-1].isdigit():
            runs.append((name, f"wet, {name[:-1]} m", float(name[:-1])))
    runs.sort(key=lambda r: -1 if r[2] is None else r[2])
    fig, (ax_f, ax_d, ax_m) = plt.subplots(3, 1, figsize=(7, 9))
    depth_mean = []
    for name, label, depth in runs:
        folder = os.path.join(a.runs, name)
        rows = series(folder)
        dx = np.array([float(r["blade_dx"]) for r in rows])
        fh = np.array([-float(r["blade_fx"]) for r in rows])
        fz = np.array([float(r["blade_fz"]) for r in rows])  # the rock lifts the blade: > 0
        dmg = np.array([float(r["damage"]) for r in rows])
        half = dx[-1] / 2
        second = dx > half
        line = (f"{label:12s} travel {dx[-1] * 1e3:.1f} mm; second half: -Fx {fh[second].mean():.0f} N, "
                f"Fz {fz[second].mean():.0f} N (up); damage {dmg[-1]:.4f} ({rows[-1]['bonds_broken']} of "
                f"{int(rows[-1]['bonds']) + int(rows[-1]['bonds_broken']) + int(rows[-1].get('bonds_removed', 0))} bonds)")
        if "blade_water_fx" in rows[0]:
            water = -np.array([float(r["blade_water_fx"]) for r in rows])
            line += (f"; pore water's part of -Fx {water[second].mean():.0f} N; lowest pore pressure "
                     f"{min(float(r['pore_p_min']) for r in rows) / 1e6:.3f} MPa; largest cavitated volume "
                     f"{max(float(r['cavitated_volume']) for r in rows) * 1e6:.2f} cm^3")
        top = bed_surface(folder)
        below = breaks_below(folder, a.cut_line, half, dx[-1])
        depth95 = np.percentile(below, 95) * 1e3 if len(below) else 0.0
        line += (f"; bed surface {top * 1e3:.1f} mm (cut depth {(top - a.cut_line) * 1e3:.1f} mm); crushed zone: "
                 f"{len(below) / (half * 1e3):.1f} breaks below the cut line per mm, depth95 {depth95:.2f} mm")
        print(line)
        ax_f.plot(dx * 1e3, smooth(list(dx), list(fh), 1e-3), label=label)
        ax_d.plot(dx * 1e3, dmg, label=label)
        if depth is None:
            ax_m.axhline(fh[second].mean(), color="k", ls="--", label="dry")
        else:
            depth_mean.append((depth, fh[second].mean()))
    if depth_mean:
        d, m = zip(*sorted(depth_mean))
        ax_m.plot(d, m, "o-", label="wet")
    dress(ax_f, "blade travel [mm]", "horizontal force -F_x [N]", legend=10)
    dress(ax_d, "blade travel [mm]", "damage (broken / initial bonds)", legend=10)
    dress(ax_m, "water depth [m]", "mean -F_x, second half [N]", legend=10)
    ax_f.set_title("rock_linear_cut: 68 deg blade, 20 mm, 1 m/s, sandstone (Helmons et al.)", fontsize=10)
    png = a.png or os.path.join(a.runs, "forces.png")
    save(fig, png)


if __name__ == "__main__":
    main()
