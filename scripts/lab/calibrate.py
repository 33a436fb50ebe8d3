#!/usr/bin/env python3
"""Calibrate micro-parameters to macro properties with the virtual lab.

    calibrate.py targets.yaml --out DIR [--max-iter N] [--tol 0.05]

Rock: targets.yaml {name, E, nu, UCS, BTS, density, [initial: {modulus, stiffness_ratio,
tensile_strength, shear_strength}], [material_out: path]}. Each iteration runs lab.py's UCS
and Brazilian tests and rescales each micro-parameter by its monotone relation (damped):
bond modulus ~ E, kn/ks raises nu, tensile strength ~ BTS, shear strength raises UCS.
Writes DIR/iterations.csv and the material file (materials: + bonds:) of the best
iteration. A target ratio UCS/BTS outside what sphere BPMs reach is reported, not hidden.

Sand: targets.yaml {name, friction_angle [deg], material: base material file (no bonds),
[confinement: [sigma3, ...] Pa], [material_out]}. Each iteration runs lab.py's triaxial at
the confinements and moves the grains' friction coefficient (friction angle rises
monotonically with it): scaled by (tan phi_t / tan phi)^3 until the target is bracketed,
then by interpolation inside the bracket.

Clay: targets.yaml {name, cohesion [Pa], material: base material file, [confinement],
[material_out]}. The same triaxial, moving the grains' DMT surface energy Gamma
(materials.<name>.surface_energy; doc/physics.md "Cohesion and adhesion"): the bed's
cohesion grows with Gamma / r, so Gamma is scaled by c_t / c until bracketed, then
interpolated. Gamma stops where the grains' equilibrium overlap would pass
MAX_DMT_OVERLAP of their radius: a target beyond that needs stiffer grains.

Adhesion: targets.yaml {name, adhesion [Pa], material: base material file (the clay,
its cohesion already calibrated), [normal: [sigma_n, ...] Pa], [interface_friction],
[material_out]}. Each iteration runs lab.py's interface shear at the normal stresses and
moves the grains' wall surface energy (materials.<name>.wall_surface_energy): scaled by
a_t / a until bracketed, then interpolated. The adhesion is the mean excess of the sliding
shear stress over the same grains' without a wall surface energy (one reference run). It stops at the grains' own surface energy,
and where the slip moves into the layer: an interface is not stronger than the soil.
"""
import argparse
import csv
import json
import math
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lab  # noqa: E402
import shear  # noqa: E402

# Measured on the first guess (bond modulus 8 GPa, kn/ks 2.5, sigma_c 5, tau_c 10 MPa):
# E/Ebar 0.4, nu 0.15, UCS/sigma_c 0.44, BTS/sigma_c 0.054: the start scales with these.
RATIOS = {"E_per_modulus": 0.4, "BTS_per_tensile": 0.054, "UCS_per_shear": 0.22}
KEYS = ["E", "nu", "UCS", "BTS"]


def material_doc(targets, p):
    """The material file: a rock whose contact modulus follows the bond modulus (so the
    contacts neither dominate nor vanish) and the parallel bonds."""
    rock = {"density": float(targets.get("density", 2650)), "youngs_modulus": float(p["modulus"]),
            "poisson_ratio": 0.25, "restitution": 0.5, "friction": 0.5}
    bonds = {"model": "parallel", "gap_ratio": 0.05, "radius_multiplier": 1.0,
             "modulus": float(p["modulus"]), "stiffness_ratio": float(p["stiffness_ratio"]),
             "tensile_strength": float(p["tensile_strength"]), "tensile_strength_sd": 0.0,
             "shear_strength": float(p["shear_strength"]), "shear_strength_sd": 0.0, "seed": 1}
    return {"materials": {"rock": rock}, "bonds": bonds}


def initial_guess(t):
    """Start from the first-guess ratios unless targets.yaml gives `initial`."""
    if "initial" in t:
        return dict(t["initial"])
    return {"modulus": t["E"] / RATIOS["E_per_modulus"], "stiffness_ratio": 6.0,
            "tensile_strength": t["BTS"] / RATIOS["BTS_per_tensile"],
            "shear_strength": t["UCS"] / RATIOS["UCS_per_shear"]}


def travel_strains(t):
    """Platen travel / specimen size that passes the peak of each test: the platen strain
    at peak is several times the rock's (soft platen contacts; point-loaded disc)."""
    return {"ucs": max(0.004, 5 * t["UCS"] / t["E"]),
            "brazilian": max(0.004, 45 * t["BTS"] / t["E"])}


class TargetError(Exception):
    """A target that no material can have: named with its value and what is allowed."""


ROCK_KEYS = set(KEYS) | {"density", "initial"}
SAND_KEYS = {"friction_angle", "material", "confinement"}
CLAY_KEYS = {"cohesion", "material", "confinement"}
ADHESION_KEYS = {"adhesion", "material", "normal", "interface_friction"}
COMMON_KEYS = {"name", "material_out"}
SAND_CONFINEMENT = [1.0e4, 2.0e4]   # default sigma3 of the sand triaxial [Pa]
CLAY_CONFINEMENT = [2.0e3, 5.0e3]   # and of the clay's: near the cohesion it is fitted to
# Measured on Chen's clay grains (radius 0.55 mm, E 50 MPa, friction 0.577): Gamma 1 J/m^2
# gave c 479 Pa, so c ~ 0.26 Gamma / r: the first guess.
COHESION_PER_GAMMA_OVER_R = 0.26
MAX_DMT_OVERLAP = 0.05    # of the radius, at the pull-off equilibrium of two grains
RESOLVED_COHESION = 500.0  # [Pa]: a two-confinement fit scatters by about 50 Pa
# Default normal stresses of the interface shear [Pa]: low, as on a cutting blade, and so
# the slip stays at the plate (at 20 kPa an adhesion of a quarter of c moved it into the layer).
ADHESION_NORMAL = [2.0e3, 5.0e3]
# Measured on the calibrated clay (r 0.5 mm, plate friction 0.364): Gamma_w 5.14 J/m^2
# raised the sliding shear stress at 5 kPa by 1.06 kPa: a ~ 0.1 Gamma_w / r. The first guess.
ADHESION_PER_GAMMA_OVER_R = 0.1
RESOLVED_ADHESION = 1000.0  # [Pa]: several times a run's scatter (0.1-0.3 kPa)


def check_keys(t, path):
    """Only targets the calibration knows: a rock's (E, nu, UCS, BTS) or a sand's
    (friction_angle), not both."""
    for k in t:
        if k not in ROCK_KEYS | SAND_KEYS | CLAY_KEYS | ADHESION_KEYS | COMMON_KEYS:
            raise TargetError(f"{path}: {k}: unsupported target; supported: rock E, nu, UCS, BTS "
                              "(with density, initial), sand friction_angle or clay cohesion (with material, "
                              "confinement), clay adhesion (with material, normal, interface_friction), name, "
                              "material_out")
    if "adhesion" in t and (any(k in t for k in KEYS) or "friction_angle" in t or "cohesion" in t):
        raise TargetError(f"{path}: adhesion: a wall target; give it alone, not with cohesion, friction_angle "
                          "or the rock targets (calibrate the clay's cohesion first, then its adhesion)")
    if "cohesion" in t and (any(k in t for k in KEYS) or "friction_angle" in t):
        raise TargetError(f"{path}: cohesion: a clay target; give it alone, not with friction_angle or the "
                          "rock targets (the grains' friction stays the base material's)")
    if "friction_angle" in t and any(k in t for k in KEYS):
        raise TargetError(f"{path}: friction_angle: a sand target; give it alone, not with the rock targets "
                          "E, nu, UCS, BTS (a rock's friction angle is not calibrated yet)")


def sand_mode(t):
    return "friction_angle" in t


def clay_mode(t):
    return "cohesion" in t


def adhesion_mode(t):
    return "adhesion" in t


def check_granular_base(t, path, default_confinement):
    if "material" not in t:
        raise TargetError(f"{path}: material: missing (the base material file that is calibrated)")
    if not os.path.exists(t["material"]):
        raise TargetError(f"{path}: material: file not found: {t['material']}")
    for v in t.get("confinement", default_confinement):
        if not v > 0:
            raise TargetError(f"{path}: confinement: {v:g} Pa is out of range: must be > 0")


def check_clay_targets(t, path):
    c = t["cohesion"]
    if not c > 0:
        raise TargetError(f"{path}: cohesion: {c:g} Pa is out of range: must be > 0 (a cohesionless bed "
                          "needs no surface energy)")
    if c < RESOLVED_COHESION:
        raise TargetError(f"{path}: cohesion: {c:g} Pa is below what the triaxial fit resolves "
                          f"(>= {RESOLVED_COHESION:g} Pa; its scatter is about 50 Pa)")
    check_granular_base(t, path, CLAY_CONFINEMENT)


def check_adhesion_targets(t, path):
    a = t["adhesion"]
    if not a >= RESOLVED_ADHESION:
        raise TargetError(f"{path}: adhesion: {a:g} Pa is below what the interface shear resolves "
                          f"(>= {RESOLVED_ADHESION:g} Pa: a run's sliding stress scatters by 0.1-0.3 kPa)")
    check_granular_base(t, path, [])
    with open(t["material"]) as f:
        grain = next(iter(yaml.safe_load(f)["materials"].values()))
    if not float(grain.get("surface_energy", 0.0)) > 0:
        raise TargetError(f"{path}: material: {t['material']} has no surface_energy: the wall surface energy is "
                          "capped by the grains' own (an interface is not stronger than the soil); calibrate "
                          "the cohesion first")
    for v in t.get("normal", ADHESION_NORMAL):
        if not v > 0:
            raise TargetError(f"{path}: normal: {v:g} Pa is out of range: must be > 0")
    if len(t.get("normal", ADHESION_NORMAL)) < 2:
        raise TargetError(f"{path}: normal: give two or more normal stresses (the line a + sigma_n tan delta)")
    if not t.get("interface_friction", shear.INTERFACE_FRICTION) >= 0:
        raise TargetError(f"{path}: interface_friction: {t['interface_friction']:g} is out of range: must be >= 0")


def check_sand_targets(t, path):
    phi = t["friction_angle"]
    if not 0.0 < phi < 90.0:
        raise TargetError(f"{path}: friction_angle: {phi:g} deg is out of range: must be > 0 and < 90")
    check_granular_base(t, path, SAND_CONFINEMENT)


def check_targets(t, path):
    """Refuse physically inconsistent targets before any run (an isotropic elastic solid
    has -1 < nu < 0.5; strengths and moduli are positive; a rock is stronger in
    compression than in tension)."""
    check_keys(t, path)
    if sand_mode(t):
        check_sand_targets(t, path)
        return
    if clay_mode(t):
        check_clay_targets(t, path)
        return
    if adhesion_mode(t):
        check_adhesion_targets(t, path)
        return
    for k in KEYS:
        if k not in t:
            raise TargetError(f"{path}: {k}: missing (required: E, nu, UCS, BTS)")
    for k in ("E", "UCS", "BTS", "density"):
        if k in t and not t[k] > 0:
            raise TargetError(f"{path}: {k}: {t[k]:g} is out of range: must be > 0")
    if not -1.0 < t["nu"] < 0.5:
        raise TargetError(f"{path}: nu: {t['nu']:g} is out of range: must be > -1 and < 0.5 "
                          "(an elastic solid with nu >= 0.5 is incompressible or unstable)")
    if not t["UCS"] > t["BTS"]:
        raise TargetError(f"{path}: UCS: {t['UCS']:g} Pa is not above BTS = {t['BTS']:g} Pa: "
                          "rock is stronger in compression than in tension")


def load_targets(path):
    """targets.yaml with its numbers as floats (YAML 1.1 reads 8.0e9 as a string)."""
    with open(path) as f:
        t = yaml.safe_load(f)
    for k in KEYS + ["density", "friction_angle", "cohesion", "adhesion", "interface_friction"]:
        if k in t:
            t[k] = float(t[k])
    for k in ("confinement", "normal"):
        if k in t:
            t[k] = [float(v) for v in t[k]]
    if "material" in t and not os.path.isabs(t["material"]):
        # Relative to the targets file's folder, or else to the working directory.
        beside = os.path.join(os.path.dirname(os.path.abspath(path)), t["material"])
        t["material"] = beside if os.path.exists(beside) else os.path.abspath(t["material"])
    for k, v in t.get("initial", {}).items():
        t["initial"][k] = float(v)
    check_targets(t, path)
    return t


# Specimen centres (dx, dy from the bed centre, m): one packing per shift. The mean over
# several packings is what a material is calibrated to (VALIDATION case 8: 3 packings).
PACKING_SHIFTS = [(0.0, 0.0), (-0.007, -0.007), (0.007, 0.007), (-0.007, 0.007), (0.007, -0.007)]


def run_packings(test, material, work, speed, strain, packings):
    """lab.py `test` on each of the first `packings` specimen positions."""
    out = []
    for k, (dx, dy) in enumerate(PACKING_SHIFTS[:packings]):
        out.append(lab.main([test, material, "--out", os.path.join(work, f"{test}{k}"), "--speed", str(speed),
                             "--strain", str(strain), f"--shift={dx},{dy}"]))
    return out


def mean_sd(values):
    """Mean and sample standard deviation (0 for one value)."""
    m = sum(values) / len(values)
    sd = (sum((v - m) ** 2 for v in values) / (len(values) - 1)) ** 0.5 if len(values) > 1 else 0.0
    return m, sd


def measure_material(targets, material, work, speed, packings=1):
    """UCS and Brazilian of a material file over `packings` packings: mean macro
    properties, their standard deviations (`sd_<key>`) and the failure pattern."""
    strains = travel_strains(targets)
    us = run_packings("ucs", material, work, speed, strains["ucs"], packings)
    bs = run_packings("brazilian", material, work, speed, strains["brazilian"], packings)
    out = {}
    for key, runs in (("E", us), ("nu", us), ("UCS", us), ("BTS", bs)):
        out[key], out["sd_" + key] = mean_sd([r[key] for r in runs])
    out["seconds"] = sum(r["wall_seconds"] for r in us + bs)
    out["tension_fraction_ucs"] = mean_sd([r["tension_fraction"] for r in us])[0]
    out["central_band_fraction_bts"] = mean_sd([r.get("central_band_fraction", float("nan")) for r in bs])[0]
    return out


def measure(targets, p, work, speed, packings=1):
    """Run UCS and Brazilian on the parameters p; return the macro properties."""
    os.makedirs(work, exist_ok=True)
    mat = os.path.join(work, "material.yaml")
    lab.write_yaml(material_doc(targets, p), mat)
    return measure_material(targets, mat, work, speed, packings)


def update(p, m, t, damp):
    """Rescale each parameter by its monotone relation; damp (0..1) is the exponent.
    UCS grows with both strengths (about sqrt(sigma_c tau_c)), so after sigma_c takes
    the BTS factor, tau_c takes what UCS still needs."""
    rE, rB, rU = t["E"] / m["E"], t["BTS"] / m["BTS"], t["UCS"] / m["UCS"]
    q = dict(p)
    q["modulus"] = p["modulus"] * rE ** damp
    if m["nu"] > 0:
        q["stiffness_ratio"] = min(20.0, max(1.0, p["stiffness_ratio"] * (t["nu"] / m["nu"]) ** (1.5 * damp)))
    q["tensile_strength"] = p["tensile_strength"] * rB ** damp
    q["shear_strength"] = p["shear_strength"] * (rU ** 1.5 / rB ** 0.5) ** damp
    return q


def errors(m, t):
    return {k: m[k] / t[k] - 1 for k in KEYS}


def write_table(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def print_row(r):
    print(f"it {r['iteration']:2d}: Ebar {r['modulus']/1e9:7.3f} GPa kn/ks {r['stiffness_ratio']:5.2f} "
          f"sc {r['tensile_strength']/1e6:7.3f} tc {r['shear_strength']/1e6:7.3f} MPa | "
          f"E {r['E']/1e9:6.3f} GPa nu {r['nu']:.3f} UCS {r['UCS']/1e6:6.3f} BTS {r['BTS']/1e6:6.3f} MPa"
          f" | max err {r['max_error']*100:5.1f}% ({r['seconds']:.0f} s)", flush=True)


def with_grain_value(base_doc, key, value):
    """The base material file with its first material's `key` set to value."""
    doc = json.loads(json.dumps(base_doc))
    first = next(iter(doc["materials"]))
    doc["materials"][first][key] = float(value)
    return doc


def lab_on_doc(test, doc, work, options):
    """lab.py `test` on a material document (written to work/material.yaml), into work/test."""
    os.makedirs(work, exist_ok=True)
    mat = os.path.join(work, "material.yaml")
    lab.write_yaml(doc, mat)
    return lab.main([test, mat, "--out", os.path.join(work, test), *options])


def measure_triaxial(t, doc, work, speed, default_confinement):
    """Triaxial Mohr-Coulomb fit of a material document: friction angle, cohesion, seconds."""
    conf = ",".join(f"{v:g}" for v in t.get("confinement", default_confinement))
    res = lab_on_doc("triaxial", doc, work, ["--confinement", conf, "--speed", str(speed)])
    return res["fit"]["friction_angle"], res["fit"]["cohesion"], res["wall_seconds"]


def next_friction(rows, target):
    """Monotone search: scale by (tan phi_t / tan phi)^3 until bracketed, then interpolate."""
    below = [r for r in rows if r["friction_angle"] < target]
    above = [r for r in rows if r["friction_angle"] >= target]
    last = rows[-1]
    if below and above:
        lo = max(below, key=lambda r: r["friction"])
        hi = min(above, key=lambda r: r["friction"])
        w = (target - lo["friction_angle"]) / (hi["friction_angle"] - lo["friction_angle"])
        return lo["friction"] + w * (hi["friction"] - lo["friction"])
    phi = last["friction_angle"] if last["friction_angle"] == last["friction_angle"] else target
    ratio = math.tan(math.radians(target)) / math.tan(math.radians(max(phi, 1.0)))
    return min(MAX_FRICTION, max(MIN_FRICTION, last["friction"] * ratio ** 3))


MIN_FRICTION, MAX_FRICTION = 0.01, 5.0


def triaxial_measurer(t, a, confinement):
    """measure(doc, work) for calibrate_grain_value: the triaxial's friction angle and cohesion."""
    def measure(doc, work):
        phi, c, secs = measure_triaxial(t, doc, work, a.speed, confinement)
        return {"friction_angle": phi, "cohesion": c}, secs
    return measure


UNITS = {"friction_angle": "deg", "cohesion": "Pa", "adhesion": "Pa", "fit_adhesion": "Pa", "grip": ""}


def calibrate_grain_value(t, a, base, knob, value, quantity, measure, next_value, at_limit, header):
    """The granular calibrations' loop: set the base material's `knob` (friction,
    surface_energy or wall_surface_energy), measure(doc, work) its properties, move the knob
    by next_value(rows) until `quantity` (friction_angle, cohesion or adhesion) is within the
    tolerance of its target; writes iterations.csv and the material of the best iteration,
    whose first line header(best) says what it measured."""
    target, rows = t[quantity], []
    for it in range(a.max_iter):
        got, secs = measure(with_grain_value(base, knob, value), os.path.join(a.out, f"it{it:02d}"))
        q = got[quantity]
        row = {"iteration": it, knob: value, **got,
               "error": abs(q / target - 1.0) if q == q else float("inf"), "seconds": secs}
        rows.append(row)
        shown = ", ".join(f"{k.replace('_', ' ')} {v:.4g} {UNITS.get(k, '')}".rstrip() for k, v in got.items())
        print(f"it {it:2d}: {knob} {value:.4g} | {shown} (target {quantity} {target:g}) ({secs:.0f} s)", flush=True)
        write_table(os.path.join(a.out, "iterations.csv"), rows)
        if row["error"] <= a.tol:
            break
        nxt = next_value(rows)
        if nxt == value:
            print(at_limit(value))
            break
        value = nxt
    best = min(rows, key=lambda r: r["error"])
    out = a.material_out or t.get("material_out") or os.path.join(a.out, "material.yaml")
    with open(out, "w") as f:
        f.write(f"# {header(best)}\n")
        yaml.safe_dump(with_grain_value(base, knob, best[knob]), f, sort_keys=False)
    print(f"material written to {out} (iteration {best['iteration']}, error {best['error'] * 100:.1f}%)")
    if best["error"] > a.tol:
        print(f"NOT CONVERGED within {a.tol * 100:.0f}%: {quantity} off; closest is iteration "
              f"{best['iteration']} (see iterations.csv)")
        return 1
    return 0


def calibrate_sand(t, a):
    with open(t["material"]) as f:
        base = yaml.safe_load(f)
    friction = float(next(iter(base["materials"].values())).get("friction", 0.5))
    return calibrate_grain_value(
        t, a, base, "friction", friction, "friction_angle", triaxial_measurer(t, a, SAND_CONFINEMENT),
        lambda rows: next_friction(rows, t["friction_angle"]),
        lambda v: f"friction at its limit {v:g}: the target is out of reach of sliding friction alone "
                  "(spheres roll: add rolling_friction to the material)",
        lambda best: f"{t.get('name', 'sand')}: calibrated by scripts/lab/calibrate.py (iteration "
                     f"{best['iteration']}): friction angle {best['friction_angle']:.3g} deg, cohesion "
                     f"{best['cohesion']:.3g} Pa")


def mean_bed_radius(bed=None):
    """Mean grain radius of the settled bed the lab cuts its specimens from."""
    with open(bed or lab.DEFAULT_BED) as f:
        radii = [float(r["radius"]) for r in csv.DictReader(f)]
    return sum(radii) / len(radii)


def max_surface_energy(grain, r):
    """Gamma at which two grains of radius r rest with an overlap of MAX_DMT_OVERLAP r:
    (4/3) E* sqrt(R*) delta^1.5 = 2 pi Gamma R*, R* = r/2, E* = E / (2 (1 - nu^2))."""
    e_star = float(grain["youngs_modulus"]) / (2.0 * (1.0 - float(grain.get("poisson_ratio", 0.3)) ** 2))
    r_eff = r / 2.0
    return 4.0 / 3.0 * e_star * math.sqrt(r_eff) * (MAX_DMT_OVERLAP * r) ** 1.5 / (2.0 * math.pi * r_eff)


def next_scaled_value(rows, knob, quantity, target, value_max):
    """Monotone search for a knob that `quantity` grows with: scale by target / measured
    until bracketed (x 4 while nothing shows), then interpolate linearly in the bracket."""
    below = [r for r in rows if not r[quantity] >= target]
    above = [r for r in rows if r[quantity] >= target]
    if below and above:
        lo = max(below, key=lambda r: r[knob])
        hi = min(above, key=lambda r: r[knob])
        q_lo = max(lo[quantity], 0.0) if lo[quantity] == lo[quantity] else 0.0
        w = (target - q_lo) / (hi[quantity] - q_lo)
        return lo[knob] + w * (hi[knob] - lo[knob])
    last = rows[-1]
    q = last[quantity]
    factor = target / q if q == q and q > 0 else 4.0
    return min(value_max, last[knob] * min(4.0, max(0.25, factor)))


def next_surface_energy(rows, target, gamma_max):
    return next_scaled_value(rows, "surface_energy", "cohesion", target, gamma_max)


def calibrate_clay(t, a):
    with open(t["material"]) as f:
        base = yaml.safe_load(f)
    grain = next(iter(base["materials"].values()))
    r = mean_bed_radius()
    gamma_max = max_surface_energy(grain, r)
    target = t["cohesion"]
    gamma = min(gamma_max, float(grain.get("surface_energy", 0.0)) or target * r / COHESION_PER_GAMMA_OVER_R)
    print(f"grains: mean radius {r * 1e3:.3g} mm; surface energy at most {gamma_max:.3g} J/m^2 "
          f"(equilibrium overlap {MAX_DMT_OVERLAP:g} r)", flush=True)
    confinement = ", ".join(f"{v:g}" for v in t.get("confinement", CLAY_CONFINEMENT))
    return calibrate_grain_value(
        t, a, base, "surface_energy", gamma, "cohesion", triaxial_measurer(t, a, CLAY_CONFINEMENT),
        lambda rows: next_surface_energy(rows, target, gamma_max),
        lambda v: f"surface energy at its limit {v:.4g} J/m^2: the target is out of reach of these grains "
                  "(raise youngs_modulus, or coarsen the grains less)",
        lambda best: f"{t.get('name', 'clay')}: calibrated by scripts/lab/calibrate.py (iteration "
                     f"{best['iteration']}): cohesion {best['cohesion']:.4g} Pa, friction angle "
                     f"{best['friction_angle']:.3g} deg (triaxial at {confinement} Pa)")


def run_shear(t, a, doc, work):
    """lab.py shear of a material document at the target's normal stresses."""
    normal = ",".join(f"{v:g}" for v in t.get("normal", ADHESION_NORMAL))
    friction = t.get("interface_friction", shear.INTERFACE_FRICTION)
    return lab_on_doc("shear", doc, work, ["--normal", normal, "--interface-friction", str(friction),
                                           "--speed", str(a.speed)])


def shear_measurer(t, a, reference):
    """measure(doc, work): the adhesion as the mean excess of the sliding shear stress over
    the cohesionless interface's (`reference`, the same grains without a wall surface
    energy, its tau / sigma_n) at each normal stress. A line fitted through two or three sliding
    stresses a few kPa apart turns their 0.1-0.3 kPa scatter into intercepts that jump
    by kPa; the excess at each stress does not. Also the fit's intercept and delta, and
    the largest grip (the slip in the layer from GRIP_SLIDES on)."""
    def measure(doc, work):
        res = run_shear(t, a, doc, work)
        grip = max(r["grip"] for r in res["runs"])
        if grip >= shear.GRIP_SLIDES:
            print(f"warning: the slip moved into the layer (grip {grip:.2f}): the adhesion measured is the soil's "
                  "strength beside the plate, its ceiling")
        excess = shear.adhesion_excess(res["runs"], reference["runs"])
        return {"adhesion": sum(excess) / len(excess), "fit_adhesion": res["fit"]["adhesion"],
                "friction_angle": res["fit"]["friction_angle"], "grip": grip}, res["wall_seconds"]
    return measure


def calibrate_adhesion(t, a):
    with open(t["material"]) as f:
        base = yaml.safe_load(f)
    grain = next(iter(base["materials"].values()))
    gamma_max = float(grain.get("surface_energy", 0.0))
    r = mean_bed_radius()
    target = t["adhesion"]
    gamma = min(gamma_max, float(grain.get("wall_surface_energy", 0.0)) or target * r / ADHESION_PER_GAMMA_OVER_R)
    print(f"grains: mean radius {r * 1e3:.3g} mm; wall surface energy at most {gamma_max:.4g} J/m^2 (the grains' "
          "own)", flush=True)
    normal = ", ".join(f"{v:g}" for v in t.get("normal", ADHESION_NORMAL))

    knob = "wall_surface_energy"
    reference = run_shear(t, a, with_grain_value(base, knob, 0.0), os.path.join(a.out, "reference"))
    ratio0 = sum(r["tau_sliding"] / r["sigma_n"] for r in reference["runs"]) / len(reference["runs"])
    print("reference (no wall surface energy): sliding shear stress " +
          ", ".join(f"{r['tau_sliding']:.4g} Pa at {r['sigma_n']:.4g} Pa" for r in reference["runs"]), flush=True)

    def next_value(rows):
        """The search over the runs that slid at the plate; a run whose slip went into the
        layer measured the soil, not the interface, and caps the knob: past it, halve the
        gap below it (or the step under 2% of it), and stop when that gap is 2% of it."""
        plate = [r for r in rows if r["grip"] < shear.GRIP_SLIDES]
        layer = [r[knob] for r in rows if r["grip"] >= shear.GRIP_SLIDES]
        nxt = next_scaled_value(plate, knob, "adhesion", target, gamma_max) if plate else 0.0
        if not layer:
            return nxt
        ceiling = min(layer)
        if 0.0 < nxt < 0.98 * ceiling:
            return nxt
        floor = max([r[knob] for r in plate if r[knob] < ceiling], default=0.0)
        return rows[-1][knob] if ceiling - floor <= 0.02 * ceiling else 0.5 * (floor + ceiling)
    return calibrate_grain_value(
        t, a, base, knob, gamma, "adhesion", shear_measurer(t, a, reference), next_value,
        lambda v: f"wall surface energy {v:.4g} J/m^2: the target is out of reach: the soil beside the plate "
                  "gives way first (the slip moved into the layer), or the grains' own surface energy is reached",
        lambda best: f"{t.get('name', 'clay')}: calibrated by scripts/lab/calibrate.py (iteration "
                     f"{best['iteration']}): adhesion {best['adhesion']:.4g} Pa over the cohesionless interface "
                     f"(tau / sigma_n {ratio0:.3g}), largest grip {best['grip']:.2f} (interface shear at {normal} Pa)")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("targets")
    ap.add_argument("--out", required=True)
    ap.add_argument("--max-iter", type=int, default=8)
    ap.add_argument("--tol", type=float, default=0.05)
    ap.add_argument("--damp", type=float, default=0.9, help="exponent of the rescaling factors")
    ap.add_argument("--speed", type=float, default=0.05)
    ap.add_argument("--material-out", default=None, help="material file (default DIR/material.yaml)")
    ap.add_argument("--packings", type=int, default=3, choices=range(1, len(PACKING_SHIFTS) + 1),
                    help="specimens cut at different places of the bed; targets are met by their mean")
    a = ap.parse_args(argv)
    try:
        t = load_targets(a.targets)
    except TargetError as e:
        print(f"calibrate: input error:\n{e}", file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    if sand_mode(t):
        return calibrate_sand(t, a)
    if clay_mode(t):
        return calibrate_clay(t, a)
    if adhesion_mode(t):
        return calibrate_adhesion(t, a)
    p = initial_guess(t)
    rows, best = [], None
    for it in range(a.max_iter):
        m = measure(t, p, os.path.join(a.out, f"it{it:02d}"), a.speed, a.packings)
        err = errors(m, t)
        row = {"iteration": it, **p, **m, **{f"err_{k}": v for k, v in err.items()},
               "max_error": max(abs(v) for v in err.values())}
        rows.append(row)
        print_row(row)
        write_table(os.path.join(a.out, "iterations.csv"), rows)
        if best is None or row["max_error"] < best[0]["max_error"]:
            best = (row, dict(p))
        if row["max_error"] <= a.tol:
            break
        p = update(p, m, t, a.damp)
    row, p_best = best
    out = a.material_out or t.get("material_out") or os.path.join(a.out, "material.yaml")
    doc = material_doc(t, p_best)
    with open(out, "w") as f:
        f.write(f"# {t.get('name', 'rock')}: calibrated by scripts/lab/calibrate.py (iteration "
                f"{row['iteration']}): E {row['E']/1e9:.3g} GPa, nu {row['nu']:.3g}, UCS "
                f"{row['UCS']/1e6:.3g} MPa, BTS {row['BTS']/1e6:.3g} MPa\n")
        yaml.safe_dump(doc, f, sort_keys=False)
    print(f"material written to {out} (iteration {row['iteration']}, max error "
          f"{row['max_error']*100:.1f}%)")
    ratio_t, ratio_m = t["UCS"] / t["BTS"], row["UCS"] / row["BTS"]
    print(f"UCS/BTS target {ratio_t:.2f}, reached {ratio_m:.2f}")
    if row["max_error"] > a.tol:
        bad = [k for k in KEYS if abs(row[f"err_{k}"]) > a.tol]
        print(f"NOT CONVERGED within {a.tol*100:.0f}%: {', '.join(bad)} off; closest is "
              f"iteration {row['iteration']} (see iterations.csv)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
