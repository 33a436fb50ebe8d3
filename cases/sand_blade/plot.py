#!/usr/bin/env python3
"""The sand_blade sweep's plot: the pore part of the blade force (wet minus drained, or
minus dry for a sweep without drained runs) against
the head at the cut at each speed, with Miedema's cavitating line, and the force histories.

    plot.py [--runs out/sand_blade] [--png FILE] [--phi 20]

Reads RUNS/summary.json (sweep.py) and each run's series.csv; prints one line per run
and writes forces.png (default RUNS/forces.png).
"""
import argparse
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "plot"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "validation"))
import cut_runs  # noqa: E402
import miedema  # noqa: E402
import validate  # noqa: E402
from cut_series import rows as series_rows, save, smooth  # noqa: E402

# The case's geometry (case.yaml): 60 deg blade of 40 mm face, 20 mm cut, 0.03 m wide.
ALPHA, DELTA, H_I, H_B, WIDTH = 60.0, math.degrees(math.atan(0.4)), 0.020, 0.040 * math.sin(math.radians(60)), 0.03


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/sand_blade")
    ap.add_argument("--png", default=None)
    ap.add_argument("--phi", type=float, default=20.0, help="internal friction angle of the grains [deg]")
    a = ap.parse_args()
    summary = cut_runs.load(os.path.join(a.runs, "summary.json"))["runs"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    speeds = sorted({r["speed"] for r in summary.values()})
    base, kind = validate.pore_reference(summary, speeds)
    heads = sorted({r["head"] for r in summary.values() if r["head"] is not None})
    for v in speeds:
        wet = sorted((r["head"], r["fx"] - base[v]["fx"]) for r in summary.values()
                     if r["speed"] == v and validate.water(r) == "darcy")
        ax1.plot([h for h, _ in wet], [f for _, f in wet], "o-", label=f"kerf, {v:g} m/s: F_wet - F_{kind}")
    hs = [heads[0] * (heads[-1] / heads[0]) ** (k / 50) for k in range(51)]
    d1 = miedema.cavitating(ALPHA, a.phi, DELTA, H_I, H_B, WIDTH, 0.0)[3]
    ax1.plot(hs, [d1 * h * H_I * WIDTH for h in hs], "k--", label=f"Miedema cavitating, d1 = {d1:.2f} (phi {a.phi:g} deg)")
    ax1.set_xscale("log")
    ax1.set_xlabel("head at the cut: ambient pressure - vapour pressure [Pa]")
    ax1.set_ylabel("pore part of the force, mean of the second half [N]")
    ax1.set_yscale("log")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    for name, r in sorted(summary.items()):
        rows = series_rows(os.path.join(a.runs, name))
        dx = [float(x["blade_dx"]) for x in rows]
        ax2.plot([d * 1e3 for d in dx], smooth(dx, [-float(x["blade_fx"]) for x in rows], 2e-3), label=name)
        line = f"{name:13s} -Fx {r['fx']:7.3f} N  -Fz {r['fz']:7.3f} N"
        if "water_fx" in r:
            line += f"  water {r['water_fx']:7.3f} N  p_min {r['pore_p_min'] / 1e3:6.1f} kPa  cavitated {r['cavitated_volume'] * 1e6:.2f} cm^3"
        print(line)
    ax2.set_xlabel("blade travel [mm]")
    ax2.set_ylabel("-F_x (2 mm mean) [N]")
    ax2.set_yscale("log")
    ax2.legend(fontsize=7, ncol=2)
    ax2.grid(alpha=0.3)
    fig.suptitle("sand_blade: 60 deg blade, 20 mm cut, saturated bed (permeability of a 0.2 mm sand)")
    save(fig, a.png or os.path.join(a.runs, "forces.png"), dpi=110)


if __name__ == "__main__":
    main()
