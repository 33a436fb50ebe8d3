#!/usr/bin/env python3
"""ctest: the virtual lab on the shipped sandstone must give UCS and BTS within 5% of its
calibration targets (E and nu are printed; they are reported, not asserted).

    check_lab.py MATERIAL.yaml TARGETS.yaml WORKDIR [KERF]
"""
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "scripts", "lab"))
import calibrate  # noqa: E402
import lab  # noqa: E402


def main():
    material, targets, work = sys.argv[1:4]
    # The calibration's platen speed: the test reproduces the calibrated run.
    kerf = ["--speed", "0.1"] + (["--kerf", sys.argv[4]] if len(sys.argv) > 4 else [])
    t = calibrate.load_targets(targets)
    strains = calibrate.travel_strains(t)
    u = lab.main(["ucs", material, "--out", os.path.join(work, "ucs"),
                  "--strain", str(strains["ucs"])] + kerf)
    b = lab.main(["brazilian", material, "--out", os.path.join(work, "bts"),
                  "--strain", str(strains["brazilian"])] + kerf)
    print(f"E {u['E']/1e9:.3f} GPa (target {t['E']/1e9:.3g}), nu {u['nu']:.3f} (target {t['nu']})")
    ok = True
    for name, got in (("UCS", u["UCS"]), ("BTS", b["BTS"])):
        err = got / t[name] - 1
        print(f"{name} {got/1e6:.3f} MPa, target {t[name]/1e6:.3f} MPa, error {err*100:+.1f}%")
        ok &= abs(err) <= 0.05
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
