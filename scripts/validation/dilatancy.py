#!/usr/bin/env python3
"""The porosity of the sand in front of a blade at the end of a cut: how far the cut
layer dilated (Miedema's n_max) and whether it still lies on the blade face.

    dilatancy.py RUN [RUN ...] [--bed BED] [--map] [--lab-map] [--json OUT]

Each RUN is a kerf output folder of a blade cut (sand_blade); its last checkpoint gives
the grains, its run.json the blade's pose and the period across it. The porosity of a
region is the fraction of points of a 0.25 mm lattice in it that lie in no grain (the
grains' images across the periodic width included): a direct volume measure, exact as
the lattice refines.

Regions, in the blade's frame (s: distance ahead of the face, u: up the face from the
cutting edge):
- face: s 0-4 mm (two grain diameters), u 2-20 mm;
- layer: s 4-12 mm, u 2-20 mm, the cut layer beyond the grains that touch the face;
- in situ (with --bed, the settled bed the runs started from): the layer before the cut,
  the bed between the cutting edge's height and 3 mm below the surface, over the 5-35 mm
  of its length the blade cuts first.
The first two hold grains in their whole extent in a cut of 20 mm depth after 20 mm of
travel or more (--map prints the porosity in 2 x 2 mm bins, to check).

The shear zone, in the bed's frame (x ahead of the cutting edge, z above it): the wedge
x 4-16 mm, z 4-14 mm, the grains that have crossed the shear plane and not yet reached the
layer on the face. Where the shear plane lies shows in --map's companion, --lab-map (2 x 2
mm bins in x and z): on the 20 mm cut of sand_blade at 0.2-0.4 m/s the porosity steps
from the bed's 0.36-0.38 to 0.40-0.47 along a line from the edge to the surface about 30
mm ahead, 25-30 deg from the horizontal, so the wedge lies behind it over its whole height.
Its in-situ twin (with --bed) is the settled bed in the same band of heights, x 5-35 mm.
"""
import argparse
import glob
import json
import math
import os

import h5py
import numpy as np
from scipy.spatial import cKDTree

LATTICE = 0.25e-3
FACE = (0.0, 0.004)
LAYER = (0.004, 0.012)
UP = (0.002, 0.020)
WEDGE_X = (0.004, 0.016)  # ahead of the cutting edge
WEDGE_Z = (0.004, 0.014)  # above it


def grains(h5):
    with h5py.File(h5, "r") as f:
        return f["particles/x"][:], f["particles/radius"][:]


def blade_frame(run):
    """The cutting edge at the run's end, the face's normal and up directions, the period
    across the blade and the deck's blade height."""
    with open(os.path.join(run, "run.json")) as f:
        info = json.load(f)
    deck, t = info["deck"], info["run"]["final_time"]
    tool = next(t for t in deck["tools"] if t["type"] == "blade")
    a = math.radians(tool["angle"])
    edge = np.array(tool["edge"]) + np.array(tool["velocity"]) * t
    period = deck["domain"]["hi"][1] - deck["domain"]["lo"][1]
    return edge, np.array([math.sin(a), 0.0, math.cos(a)]), np.array([-math.cos(a), 0.0, math.sin(a)]), period


def void_fraction(x, r, points, period):
    """Fraction of the points outside every grain; grains repeat across y with `period`.
    Grains of radii within a factor 1.25 of each other do not overlap much, so a point
    inside one lies within the 8 nearest centres."""
    lo, hi = points.min(axis=0) - 2 * r.max(), points.max(axis=0) + 2 * r.max()
    xs = np.concatenate([x + [0.0, k * period, 0.0] for k in (-1, 0, 1)])
    rs = np.concatenate([r, r, r])
    near = np.all((xs >= lo) & (xs <= hi), axis=1)
    xs, rs = xs[near], rs[near]
    if len(xs) == 0:
        return 1.0
    dist, idx = cKDTree(xs).query(points, k=list(range(1, min(8, len(xs)) + 1)))
    inside = (dist < rs[np.minimum(idx, len(xs) - 1)]).any(axis=1)
    return 1.0 - inside.mean()


def lattice(a, b):
    return np.arange(a + LATTICE / 2, b, LATTICE)


def face_points(edge, e_n, e_up, period, s_range, u_range):
    s, u, y = np.meshgrid(lattice(*s_range), lattice(*u_range), lattice(0.0, period), indexing="ij")
    p = edge + s.reshape(-1, 1) * e_n + u.reshape(-1, 1) * e_up
    p[:, 1] = y.reshape(-1)
    return p


def box_points(x_range, z_range, period):
    p = np.meshgrid(lattice(*x_range), lattice(0.0, period), lattice(*z_range), indexing="ij")
    return np.stack(p, axis=-1).reshape(-1, 3)


def shear_zone(run, show_map=False):
    """Porosity of the wedge behind the shear plane at the run's end (WEDGE_X, WEDGE_Z
    from the cutting edge)."""
    x, r = grains(final_checkpoint(run))
    edge, _, _, period = blade_frame(run)
    if show_map:
        x_bins, z_bins = np.arange(-0.004, 0.050, 0.002), np.arange(-0.006, 0.022, 0.002)
        print(f"{run}: porosity, rows z [mm] above the cutting edge, columns x [mm] ahead of it")
        print("      " + " ".join(f"{1e3 * v:5.0f}" for v in x_bins))
        for z in z_bins[::-1]:
            row = [void_fraction(x, r, box_points((edge[0] + v, edge[0] + v + 0.002),
                                                  (edge[2] + z, edge[2] + z + 0.002), period), period)
                   for v in x_bins]
            print(f"{1e3 * z:5.0f} " + " ".join(f"{v:5.2f}" for v in row))
    points = box_points((edge[0] + WEDGE_X[0], edge[0] + WEDGE_X[1]), (edge[2] + WEDGE_Z[0], edge[2] + WEDGE_Z[1]),
                        period)
    return void_fraction(x, r, points, period)


def in_situ_band(bed, edge_z, period, x_range=(0.005, 0.035)):
    """The settled bed's porosity in the shear zone's band of heights."""
    x, r = grains(bed)
    return void_fraction(x, r, box_points(x_range, (edge_z + WEDGE_Z[0], edge_z + WEDGE_Z[1]), period), period)


def final_checkpoint(run):
    return sorted(glob.glob(os.path.join(run, "checkpoint", "ckpt_*.h5")))[-1]


def run_porosity(run, show_map=False):
    """Porosity of the face strip and the layer beyond it at the run's end."""
    x, r = grains(final_checkpoint(run))
    edge, e_n, e_up, period = blade_frame(run)
    out = {name: void_fraction(x, r, face_points(edge, e_n, e_up, period, s, UP), period)
           for name, s in (("face", FACE), ("layer", LAYER))}
    if show_map:
        s_bins, u_bins = np.arange(0.0, 0.03, 0.002), np.arange(-0.004, 0.04, 0.002)
        print(f"{run}: porosity, rows u [mm] up the face from the edge, columns s [mm] ahead of it")
        print("      " + " ".join(f"{1e3 * s:5.0f}" for s in s_bins))
        for u in u_bins[::-1]:
            row = [void_fraction(x, r, face_points(edge, e_n, e_up, period, (s, s + 0.002), (u, u + 0.002)), period)
                   for s in s_bins]
            print(f"{1e3 * u:5.0f} " + " ".join(f"{v:5.2f}" for v in row))
    return out


def in_situ(bed, edge_z, period, x_range=(0.005, 0.035), below_surface=0.003):
    """Porosity of the settled bed where the layer lies before the cut: from the cutting
    edge's height to `below_surface` under the bed's top (its highest grain tops' mean over
    2 mm columns), over x_range of its length, across the full period."""
    x, r = grains(bed)
    cols = np.floor(x[:, 0] / 0.002).astype(int) * 1000 + np.floor(x[:, 1] / 0.002).astype(int)
    tops = {}
    for c, top in zip(cols, x[:, 2] + r):
        tops[c] = max(tops.get(c, -1.0), top)
    surface = float(np.mean(list(tops.values())))
    return void_fraction(x, r, box_points(x_range, (edge_z, surface - below_surface), period), period), surface


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--bed", help="the settled bed the runs started from (kerf prepare's HDF5)")
    ap.add_argument("--map", action="store_true", help="print the porosity in 2 x 2 mm bins")
    ap.add_argument("--lab-map", action="store_true",
                    help="print the porosity in 2 x 2 mm bins of x and z about the cutting edge (the shear plane)")
    ap.add_argument("--json", help="write the numbers here")
    a = ap.parse_args()
    result = {}
    if a.bed:
        edge, _, _, period = blade_frame(a.runs[0])
        n_i, surface = in_situ(a.bed, edge[2], period)
        n_band = in_situ_band(a.bed, edge[2], period)
        result["in_situ"] = {"porosity": n_i, "surface": surface, "shear_zone_band": n_band}
        print(f"in situ ({a.bed}): porosity {n_i:.3f} (bed top {1e3 * surface:.1f} mm), "
              f"{n_band:.3f} in the shear zone's band")
    for run in a.runs:
        result[run] = run_porosity(run, a.map)
        result[run]["shear_zone"] = shear_zone(run, a.lab_map)
        print(f"{run}: face {result[run]['face']:.3f}, layer {result[run]['layer']:.3f}, "
              f"shear zone {result[run]['shear_zone']:.3f}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
