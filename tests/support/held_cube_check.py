#!/usr/bin/env python3
"""held_cube_check.py OUT [weight]: tests/regression/hold/held_cube.yaml's outcome. The held
layer's four grains end where they started and its four bonds stay; the four bonds
between the layers are the run's only breaks (bonds_broken = cracks.csv's rows,
damage 4/12); the upper layer leaves with its four bonds intact (bonds_removed 4).
With `weight`, held_column.yaml's: the settled upper layer's weight on the held grains,
held_fz = -4 m g to 1e-6 (m of a 1 mm grain of 2650 kg/m^3), held_fx = held_fy = 0."""
import csv
import math
import sys
from pathlib import Path

import h5py
import numpy as np


def check_weight(out):
    with open(out / "series.csv") as f:
        last = list(csv.DictReader(f))[-1]
    weight = 4 * 2650 * 4 / 3 * math.pi * 1e-9 * 9.81
    fx, fy, fz = (float(last[k]) for k in ("held_fx", "held_fy", "held_fz"))
    if abs(fz / -weight - 1) > 1e-6 or abs(fx) > 1e-12 or abs(fy) > 1e-12:
        print(f"FAIL: held force ({fx}, {fy}, {fz}) N, expected (0, 0, {-weight:.10g}) N")
        return 1
    print(f"ok: the held grains carry {-fz:.10g} N, the upper layer's weight {weight:.10g} N")
    return 0


def main():
    out = Path(sys.argv[1])
    if sys.argv[2:] == ["weight"]:
        return check_weight(out)
    with open(out / "series.csv") as f:
        rows = list(csv.DictReader(f))
    with open(out / "cracks.csv") as f:
        cracks = list(csv.DictReader(f))
    last = rows[-1]
    got = {k: float(last[k]) for k in ("removed", "bonds", "bonds_broken", "bonds_removed", "damage")}
    want = {"removed": 4, "bonds": 4, "bonds_broken": 4, "bonds_removed": 4, "damage": 4 / 12}
    ok = True
    for k, v in want.items():
        if abs(got[k] - v) > 1e-9:  # series.csv holds 10 digits
            print(f"FAIL: {k} = {got[k]}, expected {v}")
            ok = False
    if len(cracks) != 4 or any(c["mode"] != "1" for c in cracks):
        print(f"FAIL: {len(cracks)} breaks recorded (modes {[c['mode'] for c in cracks]}), expected 4 in tension (1)")
        ok = False
    ckpt = sorted((out / "checkpoint").glob("*.h5"))[-1]
    with h5py.File(ckpt, "r") as f:
        x = f["particles/x"][:]
        v = f["particles/v"][:]
    start = np.array([[4e-3, 4e-3, 2e-3], [6e-3, 4e-3, 2e-3], [4e-3, 6e-3, 2e-3], [6e-3, 6e-3, 2e-3]])
    order = np.lexsort((x[:, 0], x[:, 1]))
    if x.shape[0] != 4 or np.abs(x[order] - start).max() != 0.0 or np.abs(v).max() != 0.0:
        print(f"FAIL: the held grains moved: {x.tolist()} at {v.tolist()} m/s")
        ok = False
    if ok:
        print("ok: 4 held grains in place, 4 bonds broken (damage 1/3), 4 removed with their grains, 4 intact")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
