#!/usr/bin/env python3
"""clump_momentum_check.py A.h5 B.h5 [MIN_COLLISIONS]: the total linear momentum of the
clumps (sum of body mass x body velocity, one term per body) in checkpoint B must equal
A's to round-off (1e-12 of the sum of |M V|), and the bodies must have exchanged momentum
in between (some body's velocity changed), so the check is not vacuous."""
import sys

import h5py
import numpy as np


def bodies(path):
    with h5py.File(path, "r") as f:
        body = f["/particles/body"][:]
        mass = f["/particles/body_mass"][:]
        vel = f["/particles/body_v"][:]
    _, first = np.unique(body, return_index=True)
    order = np.argsort(body[first])
    idx = first[order]
    return body[idx], mass[idx], vel[idx]


def main():
    ba, ma, va = bodies(sys.argv[1])
    bb, mb, vb = bodies(sys.argv[2])
    min_changed = int(sys.argv[3]) if len(sys.argv) > 3 else 50
    ok = True
    if not np.array_equal(ba, bb) or len(ba) == 0:
        print(f"FAIL: the bodies differ ({len(ba)} vs {len(bb)})")
        return 1
    pa = (ma[:, None] * va).sum(axis=0)
    pb = (mb[:, None] * vb).sum(axis=0)
    scale = (ma * np.linalg.norm(va, axis=1)).sum()
    err = np.linalg.norm(pb - pa) / scale
    changed = int((np.linalg.norm(vb - va, axis=1) > 1e-3 * np.linalg.norm(va, axis=1)).sum())
    print(f"{len(ba)} clumps, momentum {pa} -> {pb}, change {err:.3e} of sum |M V|, "
          f"{changed} clumps changed velocity")
    if not err < 1e-12:
        print("FAIL: momentum not conserved")
        ok = False
    if changed < min_changed:
        print(f"FAIL: only {changed} clumps changed velocity (< {min_changed}): too few collisions")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
