#!/usr/bin/env python3
"""Interface shear test (scripts/lab/shear.py) on the shipped calibrated clay.

    check_shear.py CLAY.yaml WORKDIR [KERF]

1. As shipped (no wall_surface_energy), at 5 and 20 kPa: the platen holds sigma_n within
   3%, the plate slides under the layer, and the sliding shear stress obeys Coulomb's bound
   on the plate, tau <= mu sigma_n: without a pull-off the plate's contacts carry exactly
   sigma_n A, so their friction cannot exceed mu sigma_n A. It must also reach half of it
   (spheres roll some, but a dense layer does not just roll over the plate).
2. With a wall surface energy, at the same stresses: an adhesion shows. At 5 kPa tau
   exceeds mu sigma_n, which no cohesionless interface can; the fitted adhesion is positive
   and at most mu N F_po / A, every grain of the lowest layer (N) pulled by its full
   pull-off F_po = 2 pi Gamma_w r onto the plate.
3. With --plate soil, at 5 kPa: the plate grips, so the slip goes into the layer (grip at
   least GRIP_SLIDES), and the layer carries more than the steel interface's Coulomb bound
   mu sigma_n but no more than the clay's own Mohr-Coulomb envelope c + sigma_n tan(phi)
   from the triaxial (the material's first line): no plane can carry more than that.
"""
import math
import os
import sys

import numpy as np
import yaml

from checks import check, outcome

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "lab"))
import lab  # noqa: E402
import shear  # noqa: E402

sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts", "validation"))
import clay  # noqa: E402

NORMAL = "5e3,20e3"
HOLD_TOL = 0.03
# The soil plate's layer dilates as it shears and the platen follows it with a lag (+4.8%
# at 5 kPa); every bound below uses the held value, so this only guards the servo.
SOIL_HOLD_TOL = 0.08
COULOMB_TOL = 0.03          # tau may exceed mu sigma_n by this (rows' noise), no more
WALL_GAMMA_FRACTION = 0.25  # wall surface energy of part 2, of the grains' own


def run(material, out, kerf, normal=NORMAL, extra=()):
    args = ["shear", material, "--out", out, "--normal", normal, *extra]
    if kerf:
        args += ["--kerf", kerf]
    return lab.main(args)


def lowest_layer(material_out):
    """Grains of the specimen whose bottom lies within a grain diameter of the plate."""
    spec = np.loadtxt(os.path.join(material_out, "specimen.csv"), delimiter=",", skiprows=1)
    bottom = spec[:, 2] - spec[:, 3]
    return spec[bottom <= bottom.min() + 2.0 * lab.PARTICLE_RADIUS_MAX]


def main():
    material, work = sys.argv[1], sys.argv[2]
    kerf = sys.argv[3] if len(sys.argv) > 3 else None
    os.makedirs(work, exist_ok=True)
    res = run(material, os.path.join(work, "shipped"), kerf)
    mu = res["interface_friction"]
    for r in res["runs"]:
        s = r["sigma_n_target"]
        check(abs(r["sigma_n"] / s - 1.0) <= HOLD_TOL, f"sigma_n {s:g} Pa held: {r['sigma_n']:.4g} Pa")
        check(r["slides_at_plate"], f"sigma_n {s:g} Pa: the plate slides under the layer (grip {r['grip']:.2f})")
        bound = mu * r["sigma_n"]
        check(0.5 * bound <= r["tau_sliding"] <= (1.0 + COULOMB_TOL) * bound,
              f"sigma_n {s:g} Pa: tau {r['tau_sliding']:.4g} Pa within [0.5, {1 + COULOMB_TOL:g}] x mu sigma_n "
              f"({bound:.4g} Pa)")

    with open(material) as f:
        doc = yaml.safe_load(f)
    grain = next(iter(doc["materials"]))
    gamma_w = WALL_GAMMA_FRACTION * float(doc["materials"][grain]["surface_energy"])
    doc["materials"][grain]["wall_surface_energy"] = gamma_w
    sticky = os.path.join(work, "sticky_wall.yaml")
    lab.write_yaml(doc, sticky)
    res = run(sticky, os.path.join(work, "sticky"), kerf)
    low = res["runs"][0]
    check(low["tau_sliding"] > (1.0 + COULOMB_TOL) * mu * low["sigma_n"],
          f"Gamma_w {gamma_w:.3g} J/m^2, sigma_n {low['sigma_n_target']:g} Pa: tau {low['tau_sliding']:.4g} Pa "
          f"above mu sigma_n ({mu * low['sigma_n']:.4g} Pa)")
    layer = lowest_layer(os.path.join(work, "sticky", "n0_5000"))
    bound = mu * np.sum(2.0 * np.pi * gamma_w * layer[:, 3]) / shear.LAYER["width"] ** 2
    a = res["fit"]["adhesion"]
    check(0.0 < a <= bound, f"adhesion {a:.4g} Pa in (0, mu N F_po / A = {bound:.4g} Pa]")

    c, phi = clay.lab_values(material)  # what calibrate.py's triaxial measured
    soil = run(material, os.path.join(work, "soil"), kerf, "5e3", ["--plate", "soil"])["runs"][0]
    s = soil["sigma_n"]
    check(abs(s / soil["sigma_n_target"] - 1.0) <= SOIL_HOLD_TOL, f"soil plate: sigma_n held: {s:.4g} Pa")
    check(not soil["slides_at_plate"], f"soil plate: the slip goes into the layer (grip {soil['grip']:.2f})")
    envelope = c + s * math.tan(math.radians(phi))
    check(mu * s < soil["tau_sliding"] <= soil["tau_peak"] <= envelope,
          f"soil plate: mu sigma_n ({mu * s:.4g} Pa) < tau sliding {soil['tau_sliding']:.4g} Pa <= peak "
          f"{soil['tau_peak']:.4g} Pa <= c + sigma_n tan(phi) ({envelope:.4g} Pa)")
    sys.exit(outcome())


if __name__ == "__main__":
    main()
