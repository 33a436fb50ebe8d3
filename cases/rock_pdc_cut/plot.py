#!/usr/bin/env python3
"""Mean cutting force against depth and broken bonds against cut length of the
rock_pdc_cut sweep (README.md has the commands).

    plot.py [--runs out/rock_pdc_cut] [--png FILE]

Reads RUNS/summary.json (sweep.py). Top: the mean -F_x over the second half of each cut
against d/R, at 0.5, 0.25 and 0.1 m/s and the 20-24 mm cuts at 0.05 m/s (on two
packings, and their mean), with the reference UCS w d; the 5 MPa cuts as squares.
Middle: F_x/(w d) against d/R over the UCS. Bottom: the broken bonds against the cut
length (the seed's crack count) of the 10R cuts (dry, 5 MPa, speeds, rake 40 deg, joint
set) and of the long cuts. Prints the table of README.md "What it shows".
"""
import argparse
import json
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "plot"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "validation"))
import rock  # noqa: E402
import sweep  # noqa: E402
from cut_series import dress, save  # noqa: E402

UCS = rock.UCS


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/rock_pdc_cut")
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    with open(os.path.join(a.runs, "summary.json")) as f:
        s = json.load(f)
    print("| run | d/R | v [m/s] | rake | -F_x [N] | F_z [N] | F_x/(w d) [MPa] | specific energy [MPa] | "
          "broken bonds per mm | grains | wall [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, r in sorted(s.items(), key=lambda kv: (kv[1]["d_over_R"], kv[0])):
        print(f"| {name} | {r['d_over_R']} | {r['speed']:g} | {r['rake']:g} | {r['fx']:.0f} | {r['fz']:.0f} | "
              f"{r['fx_per_area'] / 1e6:.0f} | {r['specific_energy'] / 1e6:.0f} | {r['cracks_per_mm']:.1f} | "
              f"{r['particles']} | {r['wall_seconds']:.0f} |")
    fig, (ax_f, ax_e, ax_c) = plt.subplots(3, 1, figsize=(7, 10))
    depth = sorted({r["d_over_R"] for n, r in s.items() if "_" not in n or n.endswith(("_long", "_long_seed4"))})
    for label, key, style in (("0.5 m/s", "", "o-"), ("0.25 m/s", "_v0.25", "v--"), ("0.1 m/s", "_v0.1", "^:"),
                              ("0.05 m/s, 20-24 mm cuts", "_long", "D-"),
                              ("the same, second packing", "_long_seed4", "d")):
        ks = [k for k in depth if f"d{k}R{key}" in s]
        if not ks:
            continue
        ax_f.plot(ks, [s[f"d{k}R{key}"]["fx"] for k in ks], style, label=label)
        ax_e.plot(ks, [s[f"d{k}R{key}"]["fx_per_area"] / UCS for k in ks], style, label=label)
    means = rock.packing_means(s)  # what the validation compares
    both = [k for k in depth if means.get(f"d{k}R_long", {}).get("packings", 1) > 1]
    if both:
        ax_f.plot(both, [means[f"d{k}R_long"]["fx"] for k in both], "k:", marker="x",
                  label="0.05 m/s, the packings' mean")
        ax_e.plot(both, [means[f"d{k}R_long"]["fx_per_area"] / UCS for k in both], "k:", marker="x",
                  label="the packings' mean")
    wet = [(r["d_over_R"], r) for n, r in s.items() if n.endswith("_5MPa")]
    if wet:
        ax_f.plot([k for k, _ in wet], [r["fx"] for _, r in wet], "ks", mfc="none", label="5 MPa (500 m), 0.5 m/s")
        ax_e.plot([k for k, _ in wet], [r["fx_per_area"] / UCS for _, r in wet], "ks", mfc="none", label="5 MPa")
    kk = np.linspace(0, max(depth), 50)
    ax_f.plot(kk, UCS * sweep.PERIOD * kk * sweep.R, "k-", lw=0.8, label="UCS w d")
    ax_e.axhline(1.0, color="k", lw=0.8)
    ax_f.axvline(33, color="grey", ls="--", lw=0.8)
    ax_f.text(33, ax_f.get_ylim()[1] * 0.9, " seed's transition", color="grey", fontsize=8)
    for name in ("d10R", "d10R_v0.25", "d10R_v0.1", "d10R_v0.05", "d10R_5MPa", "d10R_rake40", "d10R_joint60",
                 "d5R_long", "d10R_long", "d20R_long", "d5R_long_seed4", "d10R_long_seed4", "d20R_long_seed4"):
        if name in s:
            ax_c.plot(np.array(s[name]["cut_length"]) * 1e3, s[name]["cracks"], label=name)
    dress(ax_f, "depth of cut d / R", "mean -F_x, second half [N]")
    dress(ax_e, "depth of cut d / R", "F_x / (w d) over the UCS")
    dress(ax_c, "cut length [mm]", "broken bonds")
    ax_f.set_title("rock_pdc_cut: 20 deg back rake, 4 mm slab, R = 0.5 mm, pfc_seed_rock", fontsize=10)
    save(fig, a.png or os.path.join(a.runs, "forces.png"))


if __name__ == "__main__":
    main()
