#!/usr/bin/env python3
"""ctest: the virtual lab on the shipped sandstone must give UCS and BTS within 5% of its
calibration targets as the mean over three packings (specimens cut at three places of
the bed; VALIDATION case 8). E, nu and the scatter are printed, not asserted.

    check_lab.py MATERIAL.yaml TARGETS.yaml WORKDIR [KERF]
"""
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts", "lab"))
import calibrate  # noqa: E402


def main():
    material, targets, work = sys.argv[1:4]
    if len(sys.argv) > 4:
        os.environ["KERF"] = sys.argv[4]  # lab.py's default kerf
    t = calibrate.load_targets(targets)
    # The calibration's platen speed and packings: the test reproduces the calibrated runs.
    m = calibrate.measure_material(t, material, work, speed=0.1, packings=3)
    print(f"E {m['E']/1e9:.3f} +- {m['sd_E']/1e9:.3f} GPa (target {t['E']/1e9:.3g}), "
          f"nu {m['nu']:.3f} +- {m['sd_nu']:.3f} (target {t['nu']})")
    ok = True
    for name in ("UCS", "BTS"):
        err = m[name] / t[name] - 1
        print(f"{name} {m[name]/1e6:.3f} +- {m['sd_' + name]/1e6:.3f} MPa (3 packings), "
              f"target {t[name]/1e6:.3f} MPa, error of the mean {err*100:+.1f}%")
        ok &= abs(err) <= 0.05
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
