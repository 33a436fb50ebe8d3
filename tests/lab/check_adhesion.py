#!/usr/bin/env python3
"""The two calibrated blade adhesions of the clay at the stresses a blade's face carries.

    check_adhesion.py FACE_TARGETS.yaml WORKDIR [KERF]

FACE_TARGETS is cases/lab/targets/clay_chen_adhesion_face.yaml: an adhesion calibrated at
the normal stresses of clay_blade's face (its material_out, the clay of its material with
a wall surface energy). By lab.py's interface shear at the targets' stresses:

1. the clay without a wall surface energy (the targets' material) is the reference;
2. the face-calibrated clay has the targets' adhesion within ADHESION_TOL as the mean
   excess of its sliding shear stress over the reference's (calibrate.py's measure; it
   met it within 5%), and at the lower two stresses its slip stays at the plate (grip
   below shear.GRIP_SLIDES): what it measures is the interface;
3. the adhesion calibrated at 2 and 5 kPa (cases/materials/clay_chen_adhesive.yaml) at the
   face's upper two stresses moves the slip into the clay beside the plate (grip at least
   GRIP_SLIDES): a face law taken from it there would be the soil's, which is why the
   face-calibrated material exists (scripts/validation/clay.py).
"""
import os
import sys

import yaml

from checks import check, outcome

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "scripts", "lab"))
import lab  # noqa: E402
import shear  # noqa: E402

ADHESION_TOL = 0.15  # calibrate.py's 5% plus the rows' scatter (0.1-0.3 kPa a run)
LOW_STRESS_ADHESIVE = os.path.join(REPO, "cases", "materials", "clay_chen_adhesive.yaml")


def shear_runs(material, out, kerf, normal):
    args = ["shear", material, "--out", out, "--normal", ",".join(f"{s:g}" for s in normal)]
    if kerf:
        args += ["--kerf", kerf]
    return lab.main(args)["runs"]


def main():
    targets_path, work = sys.argv[1], sys.argv[2]
    kerf = sys.argv[3] if len(sys.argv) > 3 else None
    os.makedirs(work, exist_ok=True)
    with open(targets_path) as f:
        t = yaml.safe_load(f)
    base = os.path.normpath(os.path.join(os.path.dirname(targets_path), t["material"]))
    face = os.path.join(REPO, t["material_out"])
    normal = [float(s) for s in t["normal"]]

    reference = shear_runs(base, os.path.join(work, "reference"), kerf, normal)
    runs = shear_runs(face, os.path.join(work, "face"), kerf, normal)
    excess = shear.adhesion_excess(runs, reference)
    a = sum(excess) / len(excess)
    target = float(t["adhesion"])
    check(abs(a / target - 1.0) <= ADHESION_TOL,
          f"face-calibrated clay: adhesion {a:.4g} Pa (excess {', '.join(f'{e:.0f}' for e in excess)} Pa at "
          f"{', '.join(f'{s:g}' for s in normal)} Pa) within {ADHESION_TOL:.0%} of the target {target:g} Pa")
    for r in runs[:2]:
        check(r["grip"] < shear.GRIP_SLIDES,
              f"face-calibrated clay at {r['sigma_n_target']:g} Pa: slides at the plate (grip {r['grip']:.2f})")
    print(f"note face-calibrated clay at {runs[-1]['sigma_n_target']:g} Pa: grip {runs[-1]['grip']:.2f}")

    upper = normal[-2:]
    for r in shear_runs(LOW_STRESS_ADHESIVE, os.path.join(work, "low_stress"), kerf, upper):
        check(r["grip"] >= shear.GRIP_SLIDES,
              f"clay_chen_adhesive.yaml (calibrated at 2 and 5 kPa) at {r['sigma_n_target']:g} Pa: the slip goes "
              f"into the clay beside the plate (grip {r['grip']:.2f})")
    sys.exit(outcome())


if __name__ == "__main__":
    main()
