"""The clay rows of the validation: cases/clay_blade/cohesive.yaml (the clay_blade cut with
the grains' DMT surface energy calibrated to a macroscopic cohesion) against Miedema's
equilibrium of a c-phi layer (../shared/PHYSICS.md section 4) with the cohesion and
friction angle the virtual lab measured, and against the flow-type estimate
2 tan(alpha/2) tau_c h_i w (phi = delta = 0); and the same cut with the blade's adhesion
calibrated by the interface shear (cases/materials/clay_chen_adhesive.yaml) against the
equilibrium with that adhesion A = a h_b w / sin(alpha), and against the equilibrium of a
face that does not slip (the clay shears beside it: delta = phi, a = c). Which of the two
the cut is near is told by the face slip: how fast the grains touching the blade slide
up its face, against the grains a few diameters out, at the end of the cut.

That adhesion (2.49 kPa) was calibrated at 2 and 5 kPa, below the mean normal stress the
equilibrium puts on the face (about 10 kPa; a row says it), and at the face's stress its
interface test shears in the clay beside the plate, not at the plate. A third cut takes
an adhesion calibrated at the face's stresses, where the test slides at the plate
(cases/materials/clay_chen_adhesive_face.yaml, 5-15 kPa): the c-phi-a equilibrium with
that adhesion is the comparison the adhesion term is judged by.

Each cut is made on three packings (the deck's bed, seed 11, and the PACKINGS' seeds), and
the rows compare their mean (+- its standard error over the packings, which scatter by
about 20%, more than one cut's mean is uncertain by) with the reference."""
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
ADHESIVE_FACE = os.path.join(ROOT, "cases", "materials", "clay_chen_adhesive_face.yaml")
# What the run's deck does not hold: the edge's depth below the settled surface (case.yaml
# puts it 5 mm down) and the bed's bulk density (porosity 0.40). The blade, the period and
# the external friction are read from the deck each run carries (blade_geometry).
H_I, RHO_B = 0.005, 2650 * 0.60
TOL = 0.3  # VALIDATION.md case 18
PACKINGS = [12, 13]  # seeds of the beds beside the deck's (seed 11)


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
    cal = calibrated_adhesion(path)
    return cal["adhesion"], cal["wall_surface_energy"]


def calibrated_adhesion(path):
    """From a material calibrate.py wrote for an adhesion target: the adhesion [Pa], the
    wall surface energy [J/m^2], the normal stresses [Pa] of the interface shear it was
    calibrated at, and the sliding tau / sigma_n of the same clay without a wall surface
    energy there (the interface's own friction, its tan delta), from its first line."""
    with open(path) as f:
        first = f.readline()
        doc = yaml.safe_load(f)
    m = re.search(r"adhesion ([0-9.e+-]+) Pa over the cohesionless interface \(tau / sigma_n ([0-9.e+-]+)\)", first)
    n = re.search(r"interface shear at ([0-9.e+, -]+) Pa", first)
    if not m or not n:
        raise RuntimeError(f"{path}: no 'adhesion ... Pa over the cohesionless interface (tau / sigma_n ...)' and "
                           "'interface shear at ... Pa' in its first line")
    return {"adhesion": float(m.group(1)), "interface_ratio": float(m.group(2)),
            "wall_surface_energy": float(next(iter(doc["materials"].values()))["wall_surface_energy"]),
            "normal": [float(v) for v in n.group(1).split(",")]}


def one_run(a, name, sets, packing=""):
    """RUNS/clay_blade<packing>/<name> (with --reuse the run already there; packing "" is
    the deck's bed, "_s<seed>" another seed's): its means over the second half of the
    travel and its face slip."""
    run = os.path.join(a.runs, "clay_blade" + packing, name)
    if packing:
        sets = dict(sets, **{"particles.generate.seed": packing[2:]})
    if not (a.reuse and os.path.exists(os.path.join(run, "series.csv"))):
        cut_runs.run(DECK, run, sets, a.np)
    s = cut_runs.cut_summary(run)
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
    """The cohesive cut, the one with the blade adhesion calibrated at 2 and 5 kPa and the
    one with the adhesion calibrated at the face's stresses, each on the deck's bed and
    the PACKINGS' (full size only: at CI size there are no clay rows). Per cut, its
    packings' summaries, the deck's bed first."""
    if size != "full":
        return None
    _, gamma_w = adhesion_values()
    _, gamma_face = adhesion_values(ADHESIVE_FACE)
    cuts = {"cohesive": {}, "adhesive": {"materials.clay.wall_surface_energy": repr(gamma_w)},
            "adhesive_face": {"materials.clay.wall_surface_energy": repr(gamma_face)}}
    return {name: [one_run(a, name, sets, packing) for packing in [""] + [f"_s{seed}" for seed in PACKINGS]]
            for name, sets in cuts.items()}


def pooled(packings):
    """The mean of the packings' -F_x over the second half of the travel and its standard
    error (their spread over sqrt(n): the packings scatter more than one cut's mean is
    uncertain by)."""
    fx = [p["fx"] for p in packings]
    mean = sum(fx) / len(fx)
    se = (sum((f - mean) ** 2 for f in fx) / (len(fx) - 1) / len(fx)) ** 0.5 if len(fx) > 1 else float("nan")
    return mean, se


def face_normal_stress(fh, g, a):
    """The mean normal stress [Pa] on the blade's face in Miedema's dry equilibrium giving
    F_h = fh: K2 cos(delta) over the face, its length h_b / sin(alpha) times w
    (F_h = K2 sin(alpha + delta) + A cos(alpha) without pore pressure)."""
    al, d = math.radians(g["alpha"]), math.radians(g["delta"])
    length = g["h_b"] / math.sin(al)
    k2 = (fh - a * g["h_b"] * g["width"] / math.sin(al) * math.cos(al)) / math.sin(al + d)
    return k2 * math.cos(d) / (length * g["width"])


def rows(table, runs, ci):
    if ci or runs is None:
        return
    c, phi = lab_values()
    geometry = runs["cohesive"][0]["geometry"]  # one deck: the packings share the blade
    n = len(runs["cohesive"])

    def equilibrium(delta=None, a=0.0):
        """-F_h of Miedema's c-phi(-a) layer for the deck's blade; delta defaults to the deck's."""
        g = geometry
        return miedema.cohesive(g["alpha"], phi, g["delta"] if delta is None else delta, H_I, g["h_b"], g["width"], c,
                                a=a, rho_b=RHO_B)[0]

    def compared(case, quantity, name, fh):
        """The rows of cut `name`'s pooled -F_x against fh, and of each packing's; the mean."""
        mean, se = pooled(runs[name])
        err = mean / fh - 1.0
        table.add(case, quantity, f"{mean:.3f} +- {se:.2g} N ({n} packings)", f"{fh:.3f} N", f"{100 * err:+.0f}%",
                  ("pass" if abs(err) <= TOL else "FAIL") + " (30%)", False)
        table.add(case, "the same, each packing (the deck's bed first)",
                  ", ".join(f"{p['fx']:.3f}" for p in runs[name]) + " N", "-", "-", "reported", False)
        return mean

    fh_cohesive = equilibrium()
    flow = miedema.flow_type(geometry["alpha"], c, H_I, geometry["width"])
    what = f"c {c / 1e3:.1f} kPa, phi {phi:.1f} deg (lab), delta {geometry['delta']:.0f} deg"
    f0 = compared("clay_blade (cohesive)",
                  f"mean F_h over the second half of the travel vs the c-phi equilibrium, {what}", "cohesive",
                  fh_cohesive)
    table.add("clay_blade (cohesive)", "the same vs the flow-type estimate 2 tan(alpha/2) c h_i w (phi = delta = 0)",
              f"{f0:.3f} N", f"{flow:.3f} N", f"{100 * (f0 / flow - 1):+.0f}%", "reported (friction left out)", False)

    cal = calibrated_adhesion(ADHESIVE)
    ad, normal = cal["adhesion"], cal["normal"]
    fh = equilibrium(a=ad)
    fa = compared("clay_blade (adhesive)", f"the same with the blade's adhesion: vs the c-phi-a equilibrium, {what}, "
                  f"a {ad / 1e3:.2f} kPa (interface shear)", "adhesive", fh)
    table.add("clay_blade (adhesive)", "what the adhesion adds: F_h(a) / F_h(0)", f"{fa / f0:.2f}",
              f"{fh / fh_cohesive:.2f}", f"{100 * ((fa / f0) / (fh / fh_cohesive) - 1):+.0f}%", "reported", False)
    stuck = equilibrium(delta=phi, a=c)
    table.add("clay_blade (adhesive)", "the same vs the equilibrium of a face that does not slip (the clay shears "
              "beside it: delta = phi, a = c)", f"{fa:.3f} N", f"{stuck:.3f} N",
              f"{100 * (fa / stuck - 1):+.0f}%", "reported (upper bound)", False)
    table.add("clay_blade (adhesive)", "the face's mean normal stress in that c-phi-a equilibrium (K2 cos delta over "
              "the face), against the stresses the adhesion was calibrated at",
              "-", f"{face_normal_stress(fh, geometry, ad) / 1e3:.1f} kPa", "-",
              f"reported (calibrated at {', '.join(f'{v / 1e3:g}' for v in normal)} kPa)", False)

    cal = calibrated_adhesion(ADHESIVE_FACE)
    ad_face, normal_face = cal["adhesion"], cal["normal"]
    fh = equilibrium(a=ad_face)
    case = "clay_blade (adhesive, face stress)"
    fa = compared(case, f"the blade's adhesion calibrated at the face's stresses "
                  f"({', '.join(f'{v / 1e3:g}' for v in normal_face)} kPa; the equilibrium's face "
                  f"{face_normal_stress(fh, geometry, ad_face) / 1e3:.1f} kPa): vs the c-phi-a equilibrium, {what}, "
                  f"a {ad_face / 1e3:.2f} kPa", "adhesive_face", fh)
    table.add(case, "what the adhesion adds: F_h(a) / F_h(0)", f"{fa / f0:.2f}", f"{fh / fh_cohesive:.2f}",
              f"{100 * ((fa / f0) / (fh / fh_cohesive) - 1):+.0f}%", "reported", False)
    # Miedema's delta is the interface's sliding friction; the spheres on the plate slide at
    # less than their contact coefficient (they roll some), and the interface test measures it.
    delta_lab = math.degrees(math.atan(cal["interface_ratio"]))
    why = (f"the delta the interface test measures at the face's stresses (the clay without a wall surface energy "
           f"slides at tau / sigma_n {cal['interface_ratio']:.3f} at "
           f"{', '.join(f'{v / 1e3:g}' for v in normal_face)} kPa: {delta_lab:.1f} deg)")
    for name, label, a, mean in (("cohesive", "cohesive", 0.0, f0), ("adhesive_face", "adhesive, face stress",
                                                                      ad_face, fa)):
        ref = equilibrium(delta=delta_lab, a=a)
        table.add(f"clay_blade ({label})", f"the same vs the equilibrium with {why}", f"{mean:.3f} N", f"{ref:.3f} N",
                  f"{100 * (mean / ref - 1):+.0f}%", "reported", False)
    for name, case in (("cohesive", "cohesive"), ("adhesive", "adhesive"), ("adhesive_face", "adhesive, face stress")):
        table.add(f"clay_blade ({case})", "face slip at the end: median speed up the face of the grains touching "
                  "the blade / of the grains 1.5-3.5 mm in front of it, each packing",
                  ", ".join(f"{p['face_slip']:.3f} / {p['chip_slip']:.3f}" for p in runs[name]) + " m/s", "-", "-",
                  "reported", False)
