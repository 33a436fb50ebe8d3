#!/usr/bin/env python3
"""crushed_check.py RUN [RUN ...]: the crushed-grain runs of bonded_cut.yaml on several
rank counts write the same series.csv; grains crush both before and after the restart
step 1000 (so the restart tests see crushing on both sides); on every row the particles
in the run, those removed across the box and those crushed add up to the start's count;
and the crushed volume lies between that of as many of the smallest and of the largest
grains of the input file (to the 10 digits series.csv writes)."""
import csv
import math
import os
import sys


def rows(run):
    with open(os.path.join(run, "series.csv")) as f:
        return list(csv.DictReader(f))


def radii():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "data", "lattice_4k.csv")) as f:
        return [float(r["radius"]) for r in csv.DictReader(f)]


def main(runs):
    texts = [open(os.path.join(r, "series.csv")).read() for r in runs]
    for r, t in zip(runs[1:], texts[1:]):
        assert t == texts[0], f"{r}/series.csv differs from {runs[0]}/series.csv"
    series = rows(runs[0])
    start = int(float(series[0]["particles"]))
    for row in series:
        total = sum(int(float(row[k])) for k in ("particles", "removed", "crushed"))
        assert total == start, f"step {row['step']}: particles + removed + crushed = {total}, started with {start}"
    at = {int(float(r["step"])): int(float(r["crushed"])) for r in series}
    final = int(float(series[-1]["crushed"]))
    assert 0 < at[1000] < final, f"crushed {at[1000]} by step 1000 and {final} at the end: need crushes on both sides"
    vol = float(series[-1]["crushed_volume"])
    rad = radii()
    lo, hi = (final * 4.0 / 3.0 * math.pi * r**3 for r in (min(rad), max(rad)))
    assert lo * (1 - 1e-9) <= vol <= hi * (1 + 1e-9), f"crushed volume {vol} outside [{lo}, {hi}]"
    print(f"{len(runs)} runs identical; {at[1000]} crushed by step 1000, {final} by the end ({vol:.4g} m^3)")


if __name__ == "__main__":
    main(sys.argv[1:])
