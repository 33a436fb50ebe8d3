#!/usr/bin/env python3
"""Calibrate bond micro-parameters to rock macro properties with the virtual lab.

    calibrate.py targets.yaml --out DIR [--max-iter N] [--tol 0.05]

targets.yaml: {name, E, nu, UCS, BTS, density, [initial: {modulus, stiffness_ratio,
tensile_strength, shear_strength}], [material_out: path]}. Each iteration runs lab.py's UCS
and Brazilian tests and rescales each micro-parameter by its monotone relation (damped):
bond modulus ~ E, kn/ks raises nu, tensile strength ~ BTS, shear strength raises UCS.
Writes DIR/iterations.csv and the material file (materials: + bonds:) of the best
iteration. A target ratio UCS/BTS outside what sphere BPMs reach is reported, not hidden.
"""
import argparse
import csv
import os
import sys

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lab  # noqa: E402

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


def check_targets(t, path):
    """Refuse physically inconsistent targets before any run (an isotropic elastic solid
    has -1 < nu < 0.5; strengths and moduli are positive; a rock is stronger in
    compression than in tension)."""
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
    for k in KEYS + ["density"]:
        if k in t:
            t[k] = float(t[k])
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
