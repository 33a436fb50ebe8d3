"""The clay rows of the validation: cases/clay_blade/cohesive.yaml (the clay_blade cut with
the grains' DMT surface energy calibrated to a macroscopic cohesion) against Miedema's
equilibrium of a c-phi layer (../shared/PHYSICS.md section 4) with the cohesion and
friction angle the virtual lab measured, and against the flow-type estimate
2 tan(alpha/2) tau_c h_i w (phi = delta = 0); and the same cut with the blade's adhesion
calibrated by the interface shear (cases/materials/clay_chen_adhesive.yaml) against the
equilibrium with that adhesion A = a h_b w / sin(alpha), and against the equilibrium of a
face that does not slip (the clay shears beside it: delta = phi, a = c). Which of the two
the cut is near is told by the face slip: how fast the grains touching the blade slide
up its face, against the grains a few diameters out, at the end of the cut."""
import glob
import math
import os
import re

import h5py
import numpy as np
import yaml

import cut_runs
import miedema

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DECK = os.path.join(ROOT, "cases", "clay_blade", "cohesive.yaml")
MATERIAL = os.path.join(ROOT, "cases", "materials", "clay_chen_cohesive.yaml")
ADHESIVE = os.path.join(ROOT, "cases", "materials", "clay_chen_adhesive.yaml")
# What the run's deck does not hold: the edge's depth below the settled surface (case.yaml
# puts it 5 mm down) and the bed's bulk density (porosity 0.40). The blade, the period and
# the external friction are read from the deck each run carries (blade_geometry).
H_I, RHO_B = 0.005, 2650 * 0.60
TOL = 0.3  # VALIDATION.md case 18


def lab_values(path=MATERIAL):
    """The cohesion [Pa] and friction angle [deg] calibrate.py wrote in the material's
    first line: what the triaxial measured, not what was asked for."""
    with open(path) as f:
        first = f.readline()
    m = re.search(r"cohesion ([0-9.e+-]+) Pa, friction angle ([0-9.e+-]+) deg", first)
    if not m:
        raise RuntimeError(f"{path}: no 'cohesion ... Pa, friction angle ... deg' in its first line")
    return float(m.group(1)), float(m.group(2))


def adhesion_values(path=ADHESIVE):
    """The adhesion [Pa] calibrate.py measured (first line) and the wall surface energy
    [J/m^2] that gives it."""
    with open(path) as f:
        first = f.readline()
        doc = yaml.safe_load(f)
    m = re.search(r"adhesion ([0-9.e+-]+) Pa", first)
    if not m:
        raise RuntimeError(f"{path}: no 'adhesion ... Pa' in its first line")
    return float(m.group(1)), float(next(iter(doc["materials"].values()))["wall_surface_energy"])


def one_run(a, name, sets):
    """RUNS/clay_blade/<name> (with --reuse the run already there): its means and the
    rows' scatter of -F_x over the second half of the travel."""
    run = os.path.join(a.runs, "clay_blade", name)
    if not (a.reuse and os.path.exists(os.path.join(run, "series.csv"))):
        cut_runs.run(DECK, run, sets, a.np)
    s = cut_runs.cut_summary(run)
    rows = cut_runs.series_rows(run)
    late = [-float(r["blade_fx"]) for r in rows if abs(float(r["blade_dx"])) > 0.5 * s["travel"]]
    s["fx_sd"] = (sum((f - s["fx"]) ** 2 for f in late) / (len(late) - 1)) ** 0.5
    s["face_slip"], s["chip_slip"], deck = face_slip(run)
    s["geometry"] = blade_geometry(deck)
    return s


def blade_geometry(deck):
    """Miedema's blade angle alpha [deg], blade height h_b (the face's vertical extent) [m],
    width w (the period across the blade) [m] and external friction angle delta [deg], from
    a run's deck: the first tool, the domain's y extent, and the friction of the contact
    pair of the bed's material with the blade's."""
    blade = deck["tools"][0]
    alpha = float(blade["angle"])
    width = float(deck["domain"]["hi"][1]) - float(deck["domain"]["lo"][1])
    pair = {deck["particles"]["material"], blade["material"]}
    frictions = [float(p["friction"]) for p in deck.get("contact", {}).get("pairs", [])
                 if set(p["materials"]) == pair and "friction" in p]
    if not frictions:
        raise RuntimeError(f"the deck has no contact pair {sorted(pair)} with a friction: delta is not known")
    return {"alpha": alpha, "h_b": float(blade["height"]) * math.sin(math.radians(alpha)), "width": width,
            "delta": math.degrees(math.atan(frictions[0]))}


def face_slip(run):
    """Median speeds [m/s] up the blade's face, relative to the blade, of the grains touching
    it and of the grains 1.5-3.5 mm in front of it (between 1 and 9 mm up the face), in
    the run's last checkpoint, and the deck that checkpoint carries (the blade is its
    first tool)."""
    with h5py.File(sorted(glob.glob(os.path.join(run, "checkpoint", "ckpt_*.h5")))[-1], "r") as f:
        keys = f["history/surfaces/keys"][:]
        deck = yaml.safe_load(f.attrs["deck_yaml"])
        gid, x, v = f["particles/gid"][:], f["particles/x"][:], f["particles/v"][:]
        t = float(f.attrs["time"])
    blade = deck["tools"][0]
    velocity = np.array(blade["velocity"], dtype=float)
    where = {g: i for i, g in enumerate(gid)}
    # Surfaces are numbered walls first, then tools: the blade is the one after the walls.
    touching = np.array([where[g] for g in keys[keys[:, 1] == len(deck["walls"]), 0]])
    a = math.radians(blade["angle"])
    up, out = np.array([-math.cos(a), 0.0, math.sin(a)]), np.array([math.sin(a), 0.0, math.cos(a)])
    rel = (v - velocity) @ up
    d = x - (np.array(blade["edge"], dtype=float) + velocity * t)
    near = (d @ out > 1.5e-3) & (d @ out < 3.5e-3) & (d @ up > 1e-3) & (d @ up < 9e-3)
    return float(np.median(rel[touching])), float(np.median(rel[near])), deck


def runs(a, size, load):
    """The cohesive cut and the one with the calibrated blade adhesion (full size only:
    at CI size there are no clay rows)."""
    if size != "full":
        return None
    _, gamma_w = adhesion_values()
    return {"cohesive": one_run(a, "cohesive", {}),
            "adhesive": one_run(a, "adhesive", {"materials.clay.wall_surface_energy": repr(gamma_w)})}


def rows(table, runs, ci):
    if ci or runs is None:
        return
    c, phi = lab_values()
    s = runs["cohesive"]

    def equilibrium(run, delta=None, a=0.0):
        """-F_h of Miedema's c-phi(-a) layer for that run's blade; delta defaults to the deck's."""
        g = run["geometry"]
        return miedema.cohesive(g["alpha"], phi, g["delta"] if delta is None else delta, H_I, g["h_b"], g["width"], c,
                                a=a, rho_b=RHO_B)[0]

    fh = fh_cohesive = equilibrium(s)
    flow = miedema.flow_type(s["geometry"]["alpha"], c, H_I, s["geometry"]["width"])
    what = f"c {c / 1e3:.1f} kPa, phi {phi:.1f} deg (lab), delta {s['geometry']['delta']:.0f} deg"
    err = s["fx"] / fh - 1.0
    table.add("clay_blade (cohesive)", f"mean F_h over the second half of the travel vs the c-phi equilibrium, {what}",
              f"{s['fx']:.3f} N (rows scatter {s['fx_sd']:.3f} N)", f"{fh:.3f} N", f"{100 * err:+.0f}%",
              ("pass" if abs(err) <= TOL else "FAIL") + " (30%)", False)
    table.add("clay_blade (cohesive)", "the same vs the flow-type estimate 2 tan(alpha/2) c h_i w (phi = delta = 0)",
              f"{s['fx']:.3f} N", f"{flow:.3f} N", f"{100 * (s['fx'] / flow - 1):+.0f}%",
              "reported (friction left out)", False)
    ad, _ = adhesion_values()
    s = runs["adhesive"]
    fh = equilibrium(s, a=ad)
    err = s["fx"] / fh - 1.0
    table.add("clay_blade (adhesive)", f"the same with the blade's adhesion: vs the c-phi-a equilibrium, {what}, "
              f"a {ad / 1e3:.2f} kPa (interface shear)",
              f"{s['fx']:.3f} N (rows scatter {s['fx_sd']:.3f} N)", f"{fh:.3f} N", f"{100 * err:+.0f}%",
              ("pass" if abs(err) <= TOL else "FAIL") + " (30%)", False)
    f0 = runs["cohesive"]["fx"]
    table.add("clay_blade (adhesive)", "what the adhesion adds: F_h(a) / F_h(0)", f"{s['fx'] / f0:.2f}",
              f"{fh / fh_cohesive:.2f}", f"{100 * ((s['fx'] / f0) / (fh / fh_cohesive) - 1):+.0f}%", "reported",
              False)
    stuck = equilibrium(s, delta=phi, a=c)
    table.add("clay_blade (adhesive)", "the same vs the equilibrium of a face that does not slip (the clay shears "
              "beside it: delta = phi, a = c)", f"{s['fx']:.3f} N", f"{stuck:.3f} N",
              f"{100 * (s['fx'] / stuck - 1):+.0f}%", "reported (upper bound)", False)
    for name in ("cohesive", "adhesive"):
        r = runs[name]
        table.add(f"clay_blade ({name})", "face slip at the end: median speed up the face of the grains touching "
                  "the blade / of the grains 1.5-3.5 mm in front of it",
                  f"{r['face_slip']:.3f} / {r['chip_slip']:.3f} m/s", "-", "-", "reported", False)
