"""Angle of repose for the virtual lab (`lab.py repose`): a gate-release (slump) test.

A block of grains cut from the bed (COLUMN: 12 mm wide in x, 10 mm high, 5 mm deep in y,
periodic in y: a slice of a long ridge) stands on a rough floor (friction 1 with the
grains: they stick to it, as on a glued grain layer) between two frictionless gates.
Under gravity the gates move apart at --speed (default 0.1 m/s), so the block's sides
slump away grain by grain, and the run goes on until the heap is at rest. The angle of
repose is the slope of the heap's flanks: the surface profile (top of the highest grain
in 0.5 mm bins of x) is fitted by a straight line on each flank between 20% and 80% of the
heap's height; the result is the mean of the two flanks (both are reported).
"""
import glob
import math
import os
import time

import h5py
import numpy as np

import lab

COLUMN = {"width": 0.012, "height": 0.016, "depth": 0.005}
ROOM = 0.030             # floor beyond each side of the block [m]
GATE_TRAVEL = 0.015      # each gate moves this far [m], then the heap settles
SETTLE_TIME = 0.06       # [s] after the gates stop mattering
BIN = 0.0005             # profile bin width [m]
FLANK = (0.2, 0.8)       # fitted part of a flank, as fractions of the heap height
ROUGH = dict(lab.STEEL, friction=1.0)
FLOOR_ROLLING = 0.5      # rolling resistance of the grains on the floor (a rough floor)
GATE = dict(lab.STEEL, friction=0.0)


def cut_block(bed, shift):
    """Grains wholly inside the block, standing on the bed's floor (its lowest grains)."""
    c = lab.specimen_centre(bed, shift)
    r = bed[:, 3]
    floor = float((bed[:, 2] - r).min())
    keep = ((np.abs(bed[:, 0] - c[0]) <= 0.5 * COLUMN["width"] - r)
            & (np.abs(bed[:, 1] - c[1]) <= 0.5 * COLUMN["depth"] - r)
            & (bed[:, 2] + r <= floor + COLUMN["height"]))
    return bed[keep], c, floor


def make_deck(rock, mats, spec_file, spec, c, floor, speed, steps):
    c = [float(v) for v in c]
    floor = float(floor)
    materials = dict(mats)
    materials.setdefault("rough", ROUGH)
    materials.setdefault("gate", GATE)
    half = 0.5 * COLUMN["width"]
    xlo, xhi = c[0] - half - ROOM, c[0] + half + ROOM
    ylo, yhi = c[1] - 0.5 * COLUMN["depth"], c[1] + 0.5 * COLUMN["depth"]
    top = float((spec[:, 2] + spec[:, 3]).max())
    return {
        "name": "lab_repose",
        "domain": {"lo": [xlo, ylo, floor - 0.001], "hi": [xhi, yhi, top + 0.005],
                   "periodic": [False, True, False]},
        "gravity": [0, 0, -9.81],
        "time": {"steps": int(steps)},
        "materials": materials,
        "contact": {"pairs": [{"materials": [rock, "rough"], "friction": 1.0,
                               "rolling_friction": FLOOR_ROLLING}]},
        "particles": {"source": "file", "file": os.path.abspath(spec_file), "material": rock},
        "walls": [
            {"type": "plane", "name": "floor", "point": [0, 0, floor], "normal": [0, 0, 1], "material": "rough"},
            {"type": "plane", "name": "gate0", "point": [c[0] - half, 0, 0], "normal": [1, 0, 0],
             "material": "gate", "velocity": [-speed, 0, 0]},
            {"type": "plane", "name": "gate1", "point": [c[0] + half, 0, 0], "normal": [-1, 0, 0],
             "material": "gate", "velocity": [speed, 0, 0]},
        ],
        "output": {"series_interval": max(1, int(steps) // lab.SERIES_ROWS), "checkpoint_interval": 0,
                   "checkpoint_keep": 1, "progress_seconds": 0},
    }


def profile(x, z, r, xc):
    """Surface height (top of the highest grain) in bins of x: (bin centres, heights)."""
    top = z + r
    edges = np.arange(x.min() - BIN, x.max() + 2 * BIN, BIN)
    k = np.digitize(x, edges) - 1
    h = np.full(len(edges) - 1, np.nan)
    for b in np.unique(k):
        h[b] = top[k == b].max()
    centres = 0.5 * (edges[:-1] + edges[1:])
    ok = ~np.isnan(h)
    return centres[ok] - xc, h[ok]


def flank_angles(xb, h, floor):
    """Angle [deg] of each flank (left, right) from a line fitted where the profile lies
    between FLANK of the heap's height, outwards of its highest bin."""
    h = h - floor
    hmax = h.max()
    ipk = int(np.argmax(h))
    out, fits = [], []
    for side in (slice(0, ipk + 1), slice(ipk, len(h))):
        xs, hs = xb[side], h[side]
        m = (hs >= FLANK[0] * hmax) & (hs <= FLANK[1] * hmax)
        if m.sum() < 3:
            out.append(float("nan"))
            fits.append(None)
            continue
        slope, icpt = np.polyfit(xs[m], hs[m], 1)
        out.append(math.degrees(math.atan(abs(slope))))
        fits.append((float(xs[m].min()), float(xs[m].max()), float(slope), float(icpt)))
    return out, fits, float(hmax)


def plot(path, xb, h, floor, fits, angle):
    fig, ax = lab.figure(1, (7, 3.5))
    ax.plot(xb * 1e3, (h - floor) * 1e3, "k.-", label="surface (top of highest grain)")
    for f in fits:
        if f is not None:
            xs = np.array([f[0], f[1]])
            ax.plot(xs * 1e3, (f[2] * xs + f[3]) * 1e3, "r-", lw=2)
    ax.set_xlabel("x from the block centre [mm]")
    ax.set_ylabel("height [mm]")
    ax.set_aspect("equal")
    ax.set_title(f"angle of repose {angle:.1f} deg (red: fitted flanks)")
    lab.save_figure(fig, ax, path, legend=False)


def repose_test(args, rock, mats, bonds, bed):
    if lab.bonded(bonds):
        raise SystemExit(f"{args.material}: the repose test is for granular materials (no bonds)")
    speed = args.speed
    spec, c, floor = cut_block(bed, args.shift)
    spec_file = os.path.join(args.out, "specimen.csv")
    lab.save_specimen(spec, spec_file)
    deck = make_deck(rock, mats, spec_file, spec, c, floor, speed, 1)
    dt = lab.probe_dt(args.kerf, deck, args.out)
    steps = int(math.ceil((GATE_TRAVEL / speed + SETTLE_TIME) / dt))
    deck = make_deck(rock, mats, spec_file, spec, c, floor, speed, steps)
    path = os.path.join(args.out, "deck.yaml")
    lab.write_yaml(deck, path)
    out = os.path.join(args.out, "run")
    t0 = time.time()
    lab.run_kerf(args.kerf, path, out)
    wall = time.time() - t0
    with h5py.File(sorted(glob.glob(os.path.join(out, "checkpoint", "ckpt_*.h5")))[-1], "r") as f:
        x, radius = f["/particles/x"][:], f["/particles/radius"][:]
    xb, h = profile(x[:, 0], x[:, 2], radius, c[0])
    (left, right), fits, height = flank_angles(xb, h, floor)
    angle = float(np.nanmean([left, right]))
    s = lab.read_series(out)
    np.savetxt(os.path.join(args.out, "curve.csv"), np.column_stack([xb, h - floor]), delimiter=",",
               header="x,height", comments="")
    plot(os.path.join(args.out, "curve.png"), xb, h, floor, fits, angle)
    return {"test": "repose", "angle": angle, "angle_left": left, "angle_right": right,
            "heap_height": height, "particles": int(len(spec)), "particles_left": int(s["particles"][-1]),
            "kinetic_energy_final": float(s["kinetic_energy"][-1]), "speed": speed, "steps": steps, "dt": dt,
            "wall_seconds": wall}


def report(res):
    print(f"angle of repose {res['angle']:.3g} deg (flanks {res['angle_left']:.3g} and "
          f"{res['angle_right']:.3g} deg), heap {res['heap_height'] * 1e3:.3g} mm high, "
          f"{res['particles']} grains")
    print(f"run: {res['steps']} steps, {res['wall_seconds']:.1f} s wall, gate speed {res['speed']} m/s, "
          f"final kinetic energy {res['kinetic_energy_final']:.3g} J")
