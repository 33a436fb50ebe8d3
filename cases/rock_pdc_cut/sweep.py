#!/usr/bin/env python3
"""The rock_pdc_cut sweep: depth of cut, 5 MPa of water, speed, back rake and a joint set.

    sweep.py [--runs out/rock_pdc_cut] [--np 2] [--size full|ci] [--only NAME ...]
             [--set key=value ...]

Each bed (a height and a length) is prepared once (`kerf prepare`, RUNS/bed_<name>.h5);
its surface is found from the grains (the height where the solid fraction of 0.25 mm
layers falls below half its bulk value), and each cut puts the cutting edge d below it,
0.5 mm behind the bed's face plus the rake's lean d tan(b). The edge then travels
`travel` into the bed. RUNS/summary.json holds per run (README.md "Definitions"): the
means of -F_x and F_z over the second half of that travel, F_x / (w d), the specific
energy (work over the cut volume), the broken bonds per mm of cut, and the series of
broken bonds against the cut length (for plot.py).
"""
import argparse
import json
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts", "validation"))
sys.path.insert(0, os.path.join(ROOT, "scripts", "plot"))
import cut_runs  # noqa: E402
from cut_series import solid_layers  # noqa: E402
from cut_series import rows as series_rows  # noqa: E402

DECK = os.path.join(HERE, "case.yaml")
R = 0.5e-3  # mean grain radius of case.yaml [m]
PERIOD = 0.004  # slab thickness (periodic y) = the cutter's cutting width [m]
GAP = 0.5e-3  # the face's foremost point starts this far from the bed
TOOL = "cutter"
WET = {"fluid.mode": "darcy", "fluid.water_depth": 500}  # 5 MPa of still water at the bed
# The seed's joint set: bonds across it have 10 MPa tensile and shear strength and
# friction 0.25; planes 2 mm (4R) apart dipping 60 deg towards the cut's direction (+x).
JOINT = ("[{name: joint60, dip: 60, dip_direction: 90, spacing: 2.0e-3, count: 40, tensile_strength: 10.0e6, "
         "shear_strength: 10.0e6, friction: 0.25}]")

# Beds: (length, height) of the generate region [m].
# A bed or run name ending in _seed<N> is the same on another packing: the generator's seed N
# instead of the deck's (packing()).
BEDS = {"full": {"shallow": (0.022, 0.015), "mid": (0.024, 0.020), "deep": (0.030, 0.027),
                  "long_shallow": (0.038, 0.015), "long_mid": (0.040, 0.020)},
        "ci": {"ci": (0.010, 0.008)}}
# The depth cuts run at the case's speed V and at V / 2: with the mass scaling, F/(w d)
# falls with the speed (README.md "Mass scaling").
V = 0.5


def run_list(size):
    """name -> d/R, bed, speed, rake, travel, extra sets, deck; in the order they run."""
    def cut(k, bed, travel, v=V, **kw):
        return dict(d=k, bed=bed, v=v, rake=20, travel=travel, sets={}, deck=DECK, **kw)

    if size == "ci":
        # The CI cuts run at V / 2 only: the slower of the pair, the less the speed adds.
        return {f"d{k}R_v0.25": cut(k, "ci", 0.003, V / 2) for k in (4, 6)}
    runs = {}
    # Three speeds: with the mass scaling the force is not converged in speed (README
    # "Mass scaling"); the slowest is the one the validation compares with the UCS.
    for s, v in (("", V), ("_v0.25", V / 2), ("_v0.1", V / 5)):
        for k, bed in ((5, "shallow"), (10, "shallow"), (20, "mid")):
            runs[f"d{k}R{s}"] = cut(k, bed, 0.008, v)
    runs["d10R_5MPa"] = {**runs["d10R"], "sets": dict(WET)}
    # The water itself without the ambient pressure: the same Darcy water at 0 m (0.1 MPa).
    runs["d10R_0m"] = {**runs["d10R"], "sets": {**WET, "fluid.water_depth": 0}}
    # The three on seven more packings: one 8 mm cut's mean moves by 20-30% with its chips.
    for packing_suffix in tuple(f"_seed{n}" for n in range(4, 11)):
        dry = cut(10, "shallow" + packing_suffix, 0.008)
        runs[f"d10R{packing_suffix}"] = dry
        runs[f"d10R_0m{packing_suffix}"] = {**dry, "sets": {**WET, "fluid.water_depth": 0}}
        runs[f"d10R_5MPa{packing_suffix}"] = {**dry, "sets": dict(WET)}
    # At 40 deg the face's top (30 mm up) leans 19 mm forward: it reached the end wall and
    # pinched a grain there (overlap 0.5 at 5.6 mm of cut); a 15 mm face clears it.
    runs["d10R_rake40"] = {**runs["d10R"], "rake": 40, "sets": {"tools[0].height": 0.015}}
    runs["d10R_joint60"] = {**runs["d10R"], "sets": {"bonds.joints": JOINT}}
    runs["d33R"] = cut(33, "deep", 0.012)
    runs["d10R_v0.05"] = cut(10, "shallow", 0.008, V / 10)
    runs["d20R_5MPa"] = {**runs["d20R"], "sets": dict(WET)}
    # The quasi-static depth series: at 0.05 m/s the impact stress rho c v is 0.15 UCS, and
    # 20-24 mm of cut (three times the others) averages over more chips (README.md "What
    # it shows": one chip more or less moves an 8 mm cut's mean by 30-50%).
    # At 20R the chips pushed ahead of the cutter reached the end wall past 20 mm (-F_x rose
    # from 5-7 kN to 22-33 kN over the last 4 mm of a 24 mm cut): it stops at 20 mm.
    # Each on a second packing too: on the first, a slab of the bed came off over 8-18 mm of
    # the 5R and 10R cuts (README.md "Quasi-static long cuts"); scripts/validation/rock.py
    # averages a cut's packings.
    for packing_suffix in ("", "_seed4"):
        for k, bed, travel in ((5, "long_shallow", 0.024), (10, "long_shallow", 0.024), (20, "long_mid", 0.020)):
            runs[f"d{k}R_long{packing_suffix}"] = cut(k, bed + packing_suffix, travel, V / 10)
    return runs


def packing(name):
    """(the name without a trailing _seed<N>, N or None): which bed or cut a name is, and on
    which packing."""
    m = re.fullmatch(r"(.*)_seed(\d+)", name)
    return (m.group(1), int(m.group(2))) if m else (name, None)


def bed_size(size, name):
    """(length, height) of a bed, the same on every packing."""
    return BEDS[size][packing(name)[0]]


def bed_surface(path):
    """Height of the bed surface: where the solid fraction of 0.25 mm layers (by grain
    centres) falls below half of its bulk value (the layers between 2 mm and 60% of the
    highest centre)."""
    lo, layer, top = solid_layers(path, 0.25e-3)
    bulk = layer[(lo > 2e-3) & (lo < 0.6 * top)].mean()
    above = np.where((lo > 0.6 * top) & (layer < 0.5 * bulk))[0]
    return float(lo[above[0]])


def prepare(a, name, common):
    bed = os.path.abspath(os.path.join(a.runs, f"bed_{name}.h5"))
    if not os.path.exists(bed):
        length, height = bed_size(a.size, name)
        seed = packing(name)[1]
        sets = {**common, **({"particles.generate.seed": seed} if seed is not None else {}),
                "particles.generate.region_hi": f"[{length}, {PERIOD}, {height}]",
                "walls[1].point": f"[{length}, 0, 0]", "domain.hi": f"[{length + 0.006}, {PERIOD}, {height + 0.025}]"}
        cut_runs.run(DECK, bed, sets, a.np, command="prepare")
    return bed, bed_surface(bed)


def summarise(folder, spec, start_dx):
    rows = series_rows(folder)
    dx = np.array([float(r[f"{TOOL}_dx"]) for r in rows]) - start_dx  # edge travel into the bed
    # A run may go on past the travel its spec names (a longer duration than the spec's, as
    # the 24 mm run of d20R_long): its rows up to that travel are what the shorter run gives.
    rows = [r for r, x in zip(rows, dx) if x <= spec["travel"] + 1e-9]
    dx = dx[: len(rows)]
    fx = -np.array([float(r[f"{TOOL}_fx"]) for r in rows])
    fz = np.array([float(r[f"{TOOL}_fz"]) for r in rows])
    broken = np.array([float(r["bonds_broken"]) for r in rows])
    work = float(rows[-1][f"{TOOL}_work"])
    d, travel = spec["d"] * R, dx[-1]
    second = dx > 0.5 * travel
    cut = dx > 0.0
    out = {"d_over_R": spec["d"], "depth": d, "speed": spec["v"], "rake": spec["rake"], "travel": travel,
           "fx": float(fx[second].mean()), "fz": float(fz[second].mean()),
           "fx_per_area": float(fx[second].mean() / (PERIOD * d)),
           "specific_energy": work / (PERIOD * d * travel),
           "cracks_per_mm": float((broken[second][-1] - broken[second][0]) / (1e3 * (dx[second][-1] - dx[second][0]))),
           "bonds": int(rows[0]["bonds"]) + int(rows[0]["bonds_broken"]) + int(rows[0].get("bonds_removed", 0)),
           "cut_length": [float(v) for v in dx[cut]], "cracks": [float(v) for v in broken[cut]]}
    if "pore_p_min" in rows[0]:
        out["pore_p_min"] = min(float(r["pore_p_min"]) for r in rows)
        out["cavitated_volume"] = max(float(r["cavitated_volume"]) for r in rows)
    with open(os.path.join(folder, "run.json")) as f:
        info = json.load(f)["run"]
    out.update(particles=info.get("particles", 0), wall_seconds=info["wall_seconds"])
    for k in ("fx", "fz", "fx_per_area", "specific_energy", "cracks_per_mm"):
        if not math.isfinite(out[k]):
            raise RuntimeError(f"{folder}: {k} is {out[k]}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default="out/rock_pdc_cut")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--size", choices=sorted(BEDS), default="full")
    ap.add_argument("--only", nargs="+", default=None, help="run only these (names as in summary.json)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = ap.parse_args()
    common = dict(s.split("=", 1) for s in a.set)
    os.makedirs(a.runs, exist_ok=True)
    summary_path = os.path.join(a.runs, "summary.json")
    summary = cut_runs.load(summary_path) if os.path.exists(summary_path) else {}
    beds = {}
    for name, spec in run_list(a.size).items():
        if a.only and name not in a.only:
            continue
        if spec["bed"] not in beds:
            beds[spec["bed"]] = prepare(a, spec["bed"], common)
        bed, surface = beds[spec["bed"]]
        d, b = spec["d"] * R, math.radians(spec["rake"])
        start = GAP + d * math.tan(b)
        length = bed_size(a.size, spec["bed"])[0]
        sets = {**common, "particles.source": "file", "particles.file": bed,
                "domain.hi": f"[{length + 0.006}, {PERIOD}, {surface + 0.025}]", "walls[1].point": f"[{length}, 0, 0]",
                "tools[0].edge": f"[{-start}, {PERIOD / 2}, {surface - d}]", "tools[0].angle": 90 + spec["rake"],
                "tools[0].velocity": f"[{spec['v']}, 0, 0]", "time.duration": (start + spec["travel"]) / spec["v"],
                **spec["sets"]}
        folder = os.path.join(a.runs, name)
        if not os.path.exists(os.path.join(folder, "command.txt")):
            cut_runs.run(spec["deck"], folder, sets, a.np)
        summary[name] = summarise(folder, spec, start)
        summary[name]["surface"] = surface
        s = summary[name]
        print(f"{name}: -F_x {s['fx']:.1f} N, F_x/(w d) {s['fx_per_area'] / 1e6:.1f} MPa, specific energy "
              f"{s['specific_energy'] / 1e6:.1f} MPa, {s['cracks_per_mm']:.1f} cracks/mm, wall {s['wall_seconds']:.0f} s",
              flush=True)
        cut_runs.save(summary_path, summary)


if __name__ == "__main__":
    main()
