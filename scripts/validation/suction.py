#!/usr/bin/env python3
"""How much of Miedema's cavitating suction a blade cut holds: the pore pressure along the
shear plane and in front of the blade face, against full cavitation there.

    suction.py RUN [RUN ...] [--beta 27] [--surface 0.043]

Each RUN is a kerf output folder of a sand_blade cut written with fluid VTK snapshots
(`output.vtk_interval` > 0). Over the snapshots of the second half of the cut, at 10, 30,
50, 70 and 90% of the cut's height (from the cutting edge to the bed surface, --surface),
it reads the pressure p of the cell (averaged across the periodic width) on the shear plane
(from the cutting edge at --beta degrees from the horizontal) and one cell ahead of the
blade face, and gives the suction ratio

    s = (p_h - p) / (p_h - p_v),

p_h the still water's pressure at that height, p_v the vapour pressure: d1 takes s = 1 on
the whole shear plane and face; s < 0 is water above still water's pressure. Also the
fraction of those cells cavitated (the `cavitated` field).
"""
import argparse
import glob
import json
import math
import os

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

RHO_W, G = 1000.0, 9.81
HEIGHTS = (0.1, 0.3, 0.5, 0.7, 0.9)


def snapshot(path):
    """Width-averaged (x-z) cell arrays of one fluid .pvti, its origin and spacing."""
    reader = vtk.vtkXMLPImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    cells = [d - 1 for d in image.GetDimensions()]
    data = image.GetCellData()
    fields = {}
    for name in ("pressure", "cavitated"):
        values = vtk_to_numpy(data.GetArray(name)).reshape(cells[2], cells[1], cells[0])
        fields[name] = values.mean(axis=1)
    return fields, np.array(image.GetOrigin()), np.array(image.GetSpacing())


def suction(run, beta_deg, surface):
    with open(os.path.join(run, "run.json")) as f:
        info = json.load(f)
    deck, dt = info["deck"], info["model"]["dt"]
    tool = next(t for t in deck["tools"] if t["type"] == "blade")
    fluid = deck["fluid"]
    p_v, p_atm, z_top = fluid["vapour_pressure"], fluid["atmospheric_pressure"], deck["domain"]["hi"][2]
    beta, alpha = math.radians(beta_deg), math.radians(tool["angle"])
    files = sorted(glob.glob(os.path.join(run, "vtk", "fluid_*.pvti")))
    files = files[len(files) // 2:]
    if not files:
        raise SystemExit(f"{run}: no fluid VTK snapshots (run it with output.vtk_interval > 0)")
    shear, face = [], []
    for path in files:
        step = int(os.path.basename(path).split("_")[1].split(".")[0])
        fields, origin, spacing = snapshot(path)
        edge = np.array(tool["edge"]) + np.array(tool["velocity"]) * step * dt

        def sample(x, z):
            k, i = int((z - origin[2]) // spacing[2]), int((x - origin[0]) // spacing[0])
            p_h = p_atm + RHO_W * G * (z_top - z)
            return (p_h - fields["pressure"][k, i]) / (p_h - p_v), fields["cavitated"][k, i]

        zs = [edge[2] + q * (surface - edge[2]) for q in HEIGHTS]
        shear.append([sample(edge[0] + (z - edge[2]) / math.tan(beta), z) for z in zs])
        face.append([sample(edge[0] - (z - edge[2]) / math.tan(alpha) + spacing[0], z) for z in zs])
    return len(files), np.array(shear), np.array(face)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--beta", type=float, default=27.0, help="shear angle from the horizontal [deg]")
    ap.add_argument("--surface", type=float, default=0.043, help="the bed surface's height [m]")
    a = ap.parse_args()
    print("heights: " + ", ".join(f"{100 * q:.0f}%" for q in HEIGHTS) + " of the cut")
    for run in a.runs:
        n, shear, face = suction(run, a.beta, a.surface)
        print(f"{run}: {n} snapshots")
        for name, s in (("shear plane", shear), ("blade face", face)):
            print(f"  {name}: suction " + " ".join(f"{v:5.2f}" for v in s[:, :, 0].mean(axis=0)) +
                  f" (mean {s[:, :, 0].mean():.2f}); cavitated " +
                  " ".join(f"{v:4.2f}" for v in s[:, :, 1].mean(axis=0)) + f" (mean {s[:, :, 1].mean():.2f})")


if __name__ == "__main__":
    main()
