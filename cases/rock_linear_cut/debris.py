#!/usr/bin/env python3
"""The broken rock ahead of the blade, checkpoint by checkpoint, beside the blade force.

    debris.py RUN [RUN ...] [--moved 1e-3]

RUN is a run folder written with output.checkpoint_interval set (README.md "What stiffens
the deep cut" has the commands). For each checkpoint it counts the loose grains: grains
that had bonds when the bonds were made (bonds_initial > 0), have none intact now and are
not held. Of those it reports the ones ahead of the cutting edge and above the cutting
line (the edge's height), split into those that moved more than --moved from where they
lay in RUN/bed.h5 (the debris the blade pushes) and those still in place (rock broken but
not yet moved). Beside them: the mean -F_x on the blade and the pore water's part over
the travel since the previous checkpoint (series.csv). The edge's path comes from the
deck the checkpoint carries (tools[0].edge and velocity).
"""
import argparse
import csv
import glob
import os

import h5py
import numpy as np
import yaml

BOND_STATE, INTACT = 3, 1.0  # history/pairs/values: 3 doubles of the contact law, then the bond (state first)


def mean_force(rows, t0, t1, column):
    v = [-float(r[column]) for r in rows if t0 < float(r["time"]) <= t1]
    return sum(v) / len(v) if v else float("nan")


def intact_bond_counts(h5, gids):
    keys = h5["history/pairs/keys"][:]
    values = h5["history/pairs/values"][:]
    if values.shape[1] <= BOND_STATE:
        raise SystemExit("the checkpoint has no bonds")
    pairs = keys[values[:, BOND_STATE] == INTACT]
    ids, counts = np.unique(pairs.ravel(), return_counts=True)
    per = dict(zip(ids.tolist(), counts.tolist()))
    return np.array([per.get(int(g), 0) for g in gids])


def report(run, moved_limit):
    with open(os.path.join(run, "series.csv")) as f:
        rows = list(csv.DictReader(f))
    with h5py.File(os.path.join(run, "bed.h5"), "r") as bed:
        start = dict(zip(bed["particles/gid"][:].tolist(), bed["particles/x"][:]))
    print(run)
    print(f"{'travel':>8} {'-F_x':>8} {'water':>8} {'loose':>6} {'ahead':>6} {'moved':>6} {'in place':>8}")
    t_prev = 0.0
    for path in sorted(glob.glob(os.path.join(run, "checkpoint", "ckpt_*.h5"))):
        with h5py.File(path, "r") as h5:
            t = float(h5.attrs["time"])
            tool = yaml.safe_load(h5.attrs["deck_yaml"])["tools"][0]
            edge, velocity = np.array(tool["edge"], float), np.array(tool.get("velocity", [0, 0, 0]), float)
            gid = h5["particles/gid"][:]
            x = h5["particles/x"][:]
            r = h5["particles/radius"][:]
            loose = ((intact_bond_counts(h5, gid) == 0) & (h5["particles/bonds_initial"][:] > 0)
                     & ((h5["particles/flags"][:] & 1) == 0))
        if t <= t_prev:
            continue
        now = edge + velocity * t
        ahead = loose & (x[:, 0] > now[0]) & (x[:, 2] > now[2] - r)
        shift = np.array([np.linalg.norm(x[k] - start[int(g)]) for k, g in enumerate(gid)])
        moved = ahead & (shift > moved_limit)
        travel = float(np.linalg.norm(velocity * t)) * 1e3
        print(f"{travel:6.1f}mm {mean_force(rows, t_prev, t, 'blade_fx'):7.0f}N "
              f"{mean_force(rows, t_prev, t, 'blade_water_fx'):7.0f}N {loose.sum():6d} {ahead.sum():6d} "
              f"{moved.sum():6d} {(ahead & ~moved).sum():8d}")
        t_prev = t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--moved", type=float, default=1e-3, help="displacement that counts as moved [m]")
    a = ap.parse_args()
    for run in a.runs:
        report(run, a.moved)


if __name__ == "__main__":
    main()
