#!/usr/bin/env python3
"""Plot a tool's force history from a kerf run folder (OUT/series.csv).

    forces.py OUT [--tool NAME] [--png FILE]

Horizontal and vertical force on the tool against its travel, with the mean over the
second half of the run (the steady part of a cut) drawn and printed.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="kerf output folder")
    ap.add_argument("--tool", default="blade")
    ap.add_argument("--png", default=None, help="image to write (default OUT/forces.png)")
    args = ap.parse_args()
    s = read_series(os.path.join(args.out, "series.csv"))
    t = args.tool
    if f"{t}_fx" not in s:
        sys.exit(f"no tool '{t}' in series.csv (columns: {', '.join(s)})")
    travel = [1e3 * x for x in s[f"{t}_dx"]]
    # Each row is the mean over the steps since the previous row: average the rows of
    # the second half of the run.
    steps = s["step"]
    mid = 0.5 * (steps[0] + steps[-1])
    late = [i for i, st in enumerate(steps) if st > mid]
    mean = {c: sum(s[f"{t}_{c}"][i] for i in late) / len(late) for c in ("fx", "fy", "fz")}

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(travel, s[f"{t}_fx"], label="F_x (horizontal)")
    ax.plot(travel, s[f"{t}_fz"], label="F_z (vertical)")
    for c, style in (("fx", "--"), ("fz", ":")):
        ax.axhline(mean[c], color="k", ls=style, lw=0.8, label=f"mean {c} (second half) = {mean[c]:.3g} N")
    ax.set_xlabel(f"{t} travel [mm]")
    ax.set_ylabel("force of the particles on the tool [N]")
    ax.set_title(os.path.basename(os.path.normpath(args.out)))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    png = args.png or os.path.join(args.out, "forces.png")
    fig.savefig(png, dpi=120)
    print(f"{t}: mean force over the second half of the travel: "
          f"Fx {mean['fx']:.4g} N, Fy {mean['fy']:.4g} N, Fz {mean['fz']:.4g} N")
    print(f"plot: {png}")


if __name__ == "__main__":
    main()
