#!/usr/bin/env python3
"""Cutting and thrust forces of the granite_pdc runs against depth of cut and back rake.

    plot.py [--runs out/granite_pdc] [--png FILE]

Reads every finished run RUNS/<name>/ (with run.json; README.md has the commands). For each
run it takes the back rake and the tip's start from run.json, the settled surface from
bed.h5 (so the depth of cut d = surface - tip height), and prints over the steady window
(the tip's second half of its path through the rock, x from x_end/2 to x_end):
  - Fc: mean cutting force, -pdc_fx (against the motion); Fn: mean thrust, pdc_fz (up),
    each +- its standard error from the means of 0.5 mm blocks of travel (the chips are
    about that long, so the blocks are roughly independent),
  - A: the nominal cut area, the part of the raked face below the surface projected on
    the plane across the cut (README.md "Definitions"), and Fc/A, the specific energy
    (force per area = work per nominal volume of a linear cut), beside the granite's UCS,
  - Es(work): the pdc_work gained over the window over A times the window's length (the
    same quantity from doc/output.md's work column, as a check),
  - Fn/Fc, the drag ratio against tan(rake + interface friction) (Detournay & Defourny).
"""
import argparse
import glob
import json
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "plot"))
from cut_series import dress, rows as series, smooth, save  # noqa: E402

UCS = 38.44e6        # the calibrated granite's UCS [Pa] (cases/lab/README.md; the target is 40.2 MPa)
FRICTION = 0.3       # the pdc material's friction with the rock (case.yaml; the lower one governs)


def bed_surface(folder, dz=0.5e-3):
    """Height of the settled surface: where the solid fraction of dz layers (by particle
    centres, away from the walls) falls below half its value in the bed's body (1-4 mm),
    interpolated linearly inside the layer where it does."""
    with h5py.File(os.path.join(folder, "bed.h5"), "r") as f:
        x, r = f["/particles/x"][:], f["/particles/radius"][:]
    inner = (x[:, 0] > 2e-3) & (x[:, 0] < 12e-3) & (x[:, 1] > 2e-3) & (x[:, 1] < 14e-3)
    edges = np.arange(0.0, x[inner, 2].max() + 2 * dz, dz)
    frac = np.histogram(x[inner, 2], bins=edges, weights=4.0 / 3.0 * np.pi * r[inner] ** 3)[0]
    mid = 0.5 * (edges[:-1] + edges[1:])
    half = 0.5 * frac[(mid > 1e-3) & (mid < 4e-3)].mean()
    k = np.where((mid > 4e-3) & (frac < half))[0][0]
    return mid[k - 1] + (frac[k - 1] - half) / (frac[k - 1] - frac[k]) * dz


def cut_area(diameter, rake_deg, depth):
    """Area of the raked circular face below the surface, projected along the motion:
    the face's projection is an ellipse of semi-axes R (across) and R cos b (up), so the
    area is cos b times the circular segment of height d / cos b."""
    R, c = 0.5 * diameter, math.cos(math.radians(rake_deg))
    h = min(depth / c, 2 * R)
    return c * (R * R * math.acos((R - h) / R) - (R - h) * math.sqrt(max(2 * R * h - h * h, 0.0)))


def analyse(folder):
    with open(os.path.join(folder, "run.json")) as f:
        tool = json.load(f)["deck"]["tools"][0]
    rows = series(folder)
    x0, z_tip = tool["position"][0], tool["position"][2]
    tip_x = x0 + np.array([float(r["pdc_dx"]) for r in rows])
    fc = -np.array([float(r["pdc_fx"]) for r in rows])
    fn = np.array([float(r["pdc_fz"]) for r in rows])
    work = np.array([float(r["pdc_work"]) for r in rows])
    depth = bed_surface(folder) - z_tip
    area = cut_area(tool["diameter"], tool["back_rake"], depth)
    x_end = tip_x[-1]
    win = (tip_x > x_end / 2) & (tip_x <= x_end)
    k0, k1 = np.where(win)[0][[0, -1]]
    es_work = (work[k1] - work[k0]) / (area * (tip_x[k1] - tip_x[k0]))
    block = np.floor((tip_x[win] - x_end / 2) / 0.5e-3)
    def stderr(v):
        means = [v[win][block == b].mean() for b in np.unique(block)]
        return np.std(means, ddof=1) / math.sqrt(len(means))
    return dict(rake=tool["back_rake"], depth=depth, area=area, fc=fc[win].mean(), fn=fn[win].mean(),
                fc_se=stderr(fc), fn_se=stderr(fn),
                es_work=es_work, tip_x=tip_x, fc_series=fc, x_end=x_end,
                bonds_broken=int(rows[-1]["bonds_broken"]), bonds=int(rows[-1]["bonds"]) + int(rows[-1]["bonds_broken"]) + int(rows[-1].get("bonds_removed", 0)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/granite_pdc")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    runs = []
    for s in sorted(glob.glob(os.path.join(a.runs, "*", "run.json"))):  # finished runs
        folder = os.path.dirname(s)
        r = analyse(folder)
        r["name"] = os.path.basename(folder)
        runs.append(r)
        print(f"{r['name']:12s} rake {r['rake']:4.0f} deg, d {r['depth'] * 1e3:.2f} mm, A {r['area'] * 1e6:.2f} mm^2, "
              f"tip in the rock to x {r['x_end'] * 1e3:.1f} mm: Fc {r['fc']:.1f} +- {r['fc_se']:.1f} N, "
              f"Fn {r['fn']:.1f} +- {r['fn_se']:.1f} N, "
              f"Fc/A {r['fc'] / r['area'] / 1e6:.1f} MPa ({r['fc'] / r['area'] / UCS:.2f} UCS), "
              f"Es(work) {r['es_work'] / 1e6:.1f} MPa, Fn/Fc {r['fn'] / r['fc']:.2f} "
              f"(tan(rake + atan {FRICTION}) = {math.tan(math.radians(r['rake']) + math.atan(FRICTION)):.2f}); "
              f"bonds broken {r['bonds_broken']} of {r['bonds']}")
    fig, (ax_t, ax_d, ax_r) = plt.subplots(3, 1, figsize=(7, 10))
    for r in runs:
        ax_t.plot(r["tip_x"] * 1e3, smooth(list(r["tip_x"]), list(r["fc_series"]), 0.5e-3),
                  label=f"{r['rake']:.0f} deg, d {r['depth'] * 1e3:.1f} mm")
    for rake in sorted({r["rake"] for r in runs}):
        sel = sorted((r for r in runs if r["rake"] == rake), key=lambda r: r["depth"])
        d = [r["depth"] * 1e3 for r in sel]
        ax_d.errorbar(d, [r["fc"] for r in sel], [r["fc_se"] for r in sel], fmt="o-", capsize=3,
                      label=f"Fc, rake {rake:.0f} deg")
        ax_d.errorbar(d, [r["fn"] for r in sel], [r["fn_se"] for r in sel], fmt="s--", capsize=3,
                      label=f"Fn, rake {rake:.0f} deg")
    if runs:
        dd = np.linspace(0.2e-3, max(r["depth"] for r in runs) * 1.1, 30)
        ax_d.plot(dd * 1e3, [UCS * cut_area(0.019, 20, x) for x in dd], "k:", label="UCS x A (rake 20 deg)")
    by_rake = {}
    for r in runs:
        by_rake.setdefault(round(r["depth"] * 1e4), []).append(r)
    for group in by_rake.values():
        if len(group) > 1:
            group.sort(key=lambda r: r["rake"])
            ax_r.plot([r["rake"] for r in group], [r["fc"] / r["area"] / 1e6 for r in group], "o-",
                      label=f"Fc/A, d {group[0]['depth'] * 1e3:.1f} mm")
            ax_r.plot([r["rake"] for r in group], [r["fn"] / r["area"] / 1e6 for r in group], "s--",
                      label=f"Fn/A, d {group[0]['depth'] * 1e3:.1f} mm")
    ax_r.axhline(UCS / 1e6, color="k", ls=":", label="UCS")
    dress(ax_t, "tip position x [mm] (the rock starts at 0)", "cutting force -F_x [N]")
    dress(ax_d, "depth of cut [mm]", "mean force, steady window [N]")
    dress(ax_r, "back rake [deg]", "force per cut area [MPa]")
    ax_t.set_title("granite_pdc: 19 mm PDC cutter in granite at 1 m/s", fontsize=10)
    save(fig, a.png or os.path.join(a.runs, "forces.png"))


if __name__ == "__main__":
    main()
