#!/usr/bin/env python3
"""ctest: the virtual lab's servo-confined triaxial test and the angle-of-repose test.

    check_triaxial.py sand SAND.yaml WORKDIR [KERF]
    check_triaxial.py rock ROCK.yaml WORKDIR [KERF]
    check_triaxial.py clay CLAY.yaml WORKDIR [KERF] --targets TARGETS.yaml

sand: triaxial at 10 and 20 kPa on the shipped sand: the lateral walls hold sigma3
within 5% (each wall, every row up to the peak) and 2% (mean), the peak rises with the
confinement, the Mohr-Coulomb fit gives a friction angle of 10-45 deg and a cohesion
below 10% of the larger confinement (a cohesionless material); then the repose test on
the sand with its friction and with friction 0.05: both angles 5-45 deg, the rougher sand
steeper by more than 1 deg.

rock: the shipped sandstone with a Mohr-Coulomb bond shear limit (bonds.friction_angle
30 deg, the rest as calibrated) at 0.5 and 2 MPa: the walls hold sigma3 as above and the
peak rises with the confinement. The friction angle is printed, not asserted: this
bonded-sphere rock has little (N ~ 0.7-1.6 between runs; cases/lab/README.md), and
the sandstone as calibrated, its bonds failing in shear at tau_c whatever the normal
stress, has about none.

clay: the shipped calibrated clay (DMT surface energy) at the targets' confinements: the
walls hold sigma3, the peak rises, and the fitted cohesion is within COHESION_TOL of the
target (calibrate.py met it within 5%; neighbouring iterations scatter by about 6%); the
same grains without the surface energy (linear cohesion only) fit a cohesion below 10% of
it: the DMT term is what makes the bed cohesive.
"""
import os
import sys

import yaml

from checks import check, outcome

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts", "lab"))
import lab  # noqa: E402

SMOOTH = 0.05   # friction of the smooth sand in the repose comparison
COHESION_TOL = 0.15  # the calibration's 5% plus twice the scatter between packings



def check_confinement(res):
    for r in res["runs"]:
        s3 = r["sigma3_target"]
        check(r["sigma3_max_deviation_to_peak"] <= 0.05,
              f"sigma3 {s3:g} Pa: every lateral wall within 5% up to the peak "
              f"({r['sigma3_max_deviation_to_peak'] * 100:.2f}%)")
        check(abs(r["sigma3_mean_to_peak"] / s3 - 1.0) <= 0.02,
              f"sigma3 {s3:g} Pa: mean held within 2% ({r['sigma3_mean_to_peak']:.6g} Pa)")
        check(abs(r["isotropic_sigma1"] / s3 - 1.0) <= 0.05,
              f"sigma3 {s3:g} Pa: isotropic phase reached the axial stress within 5% ({r['isotropic_sigma1']:.6g} Pa)")


def peaks_rise(res):
    runs = sorted(res["runs"], key=lambda r: r["sigma3_target"])
    for a, b in zip(runs, runs[1:]):
        check(b["sigma1_peak"] > a["sigma1_peak"],
              f"peak sigma1 rises with confinement: {a['sigma1_peak']:.5g} Pa at {a['sigma3_target']:g}, "
              f"{b['sigma1_peak']:.5g} Pa at {b['sigma3_target']:g}")


def with_friction(path, friction, out):
    with open(path) as f:
        doc = yaml.safe_load(f)
    doc["materials"][next(iter(doc["materials"]))]["friction"] = friction
    lab.write_yaml(doc, out)
    return out


def sand(material, work):
    res = lab.main(["triaxial", material, "--out", os.path.join(work, "triaxial"), "--confinement", "1e4,2e4",
                    "--speed", "0.05"])
    check_confinement(res)
    peaks_rise(res)
    fit = res["fit"]
    check(10.0 <= fit["friction_angle"] <= 45.0, f"friction angle {fit['friction_angle']:.3g} deg in 10-45")
    check(abs(fit["cohesion"]) <= 0.1 * 2e4, f"cohesion {fit['cohesion']:.3g} Pa ~ 0 (below 2 kPa)")
    os.makedirs(work, exist_ok=True)
    with open(material) as f:
        mu = next(iter(yaml.safe_load(f)["materials"].values()))["friction"]
    rough = lab.main(["repose", material, "--out", os.path.join(work, "repose_rough")])
    smooth = lab.main(["repose", with_friction(material, SMOOTH, os.path.join(work, "smooth.yaml")),
                       "--out", os.path.join(work, "repose_smooth")])
    for name, r in (("friction %g" % mu, rough), ("friction %g" % SMOOTH, smooth)):
        check(5.0 <= r["angle"] <= 45.0, f"angle of repose {r['angle']:.3g} deg ({name}) in 5-45")
    check(rough["angle"] > smooth["angle"] + 1.0,
          f"rougher grains stand steeper: {rough['angle']:.3g} deg (friction {mu:g}) vs "
          f"{smooth['angle']:.3g} deg (friction {SMOOTH:g})")


def rock(material, work):
    os.makedirs(work, exist_ok=True)
    with open(material) as f:
        doc = yaml.safe_load(f)
    doc["bonds"]["friction_angle"] = 30.0
    mat = os.path.join(work, "rock_phi30.yaml")
    lab.write_yaml(doc, mat)
    res = lab.main(["triaxial", mat, "--out", os.path.join(work, "triaxial"), "--confinement", "5e5,2e6",
                    "--speed", "0.2", "--strain", "0.008"])
    check_confinement(res)
    peaks_rise(res)
    fit = res["fit"]
    print(f"(not asserted) Mohr-Coulomb N {fit['N']:.3g}, friction angle {fit['friction_angle']:.3g} deg")


def clay(material, work, targets):
    with open(targets) as f:
        t = yaml.safe_load(f)
    target = float(t["cohesion"])
    conf = ",".join(f"{float(v):g}" for v in t["confinement"])
    res = lab.main(["triaxial", material, "--out", os.path.join(work, "triaxial"), "--confinement", conf,
                    "--speed", "0.05"])
    check_confinement(res)
    peaks_rise(res)
    c = res["fit"]["cohesion"]
    check(abs(c / target - 1.0) <= COHESION_TOL,
          f"cohesion {c:.4g} Pa within {COHESION_TOL * 100:.0f}% of the target {target:g} Pa")
    os.makedirs(work, exist_ok=True)
    with open(material) as f:
        doc = yaml.safe_load(f)
    doc["materials"][next(iter(doc["materials"]))]["surface_energy"] = 0.0
    plain = os.path.join(work, "linear_cohesion_only.yaml")
    lab.write_yaml(doc, plain)
    res0 = lab.main(["triaxial", plain, "--out", os.path.join(work, "triaxial_linear"), "--confinement", conf,
                     "--speed", "0.05"])
    c0 = res0["fit"]["cohesion"]
    check(c0 < 0.1 * target, f"without the surface energy the cohesion is {c0:.3g} Pa (< 10% of the target)")


def main():
    args = sys.argv[1:]
    targets = None
    if "--targets" in args:
        k = args.index("--targets")
        targets = args[k + 1]
        del args[k:k + 2]
    mode, material, work = args[:3]
    if len(args) > 3:
        os.environ["KERF"] = args[3]  # lab.py's default kerf
    if mode == "clay":
        clay(material, work, targets)
    else:
        {"sand": sand, "rock": rock}[mode](material, work)
    return outcome()


if __name__ == "__main__":
    sys.exit(main())
