"""The rock rows of the validation: cases/rock_pdc_cut's depth sweep against the ductile
cutting model of ../shared/PHYSICS.md section 4 (F_s = eps w d with eps about the UCS,
F_n = zeta eps w d, zeta = tan(rake + interface friction)) and the seed's transition
depth (d/R about 33)."""
import math
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SWEEP = os.path.join(ROOT, "cases", "rock_pdc_cut", "sweep.py")
sys.path.insert(0, os.path.dirname(SWEEP))
import sweep  # noqa: E402

UCS = 120.5e6  # the calibrated pfc_seed_rock's UCS (cases/lab/README.md; the seed's 121 MPa)
RAKE, MU_STEEL = 20.0, 0.4  # the cutter's back rake [deg] and the steel's friction (case.yaml)
SEED_TRANSITION = 33  # d/R where the seed's mean force leaves the line (its Fig. 9)
# A depth is past the transition when its F/(w d) falls this far below the mean of the
# shallower ones: chipping removes rock with less force per cut area than crushing.
DROP = 0.25
# The CI band for eps/UCS (doc/validation.md "Rock"): the mean F/(w d) of the CI cuts
# at V / 2 over the UCS.
CI_BAND = (0.5, 4.0)
# The sweep's depth series (cases/rock_pdc_cut/sweep.py): run-name suffix, speed, and how
# the rows name it. The long series is the slowest, so each depth's row compares it.
SPEEDS = (("", sweep.V, f"{sweep.V:g} m/s"), ("_v0.25", sweep.V / 2, f"{sweep.V / 2:g} m/s"),
          ("_v0.1", sweep.V / 5, f"{sweep.V / 5:g} m/s"), ("_long", sweep.V / 10, f"{sweep.V / 10:g} m/s, 20-24 mm cuts"))
# A run of one of those series: d<k>R and its suffix.
_DEPTH_SERIES = re.compile(r"d\d+R(" + "|".join(re.escape(key) for key, _, _ in SPEEDS) + ")")


def runs(a, size, load):
    """Runs (or, with --reuse, reads) the sweep's depth cuts into RUNS/rock_pdc_cut."""
    folder = os.path.join(a.runs, "rock_pdc_cut")
    summary = os.path.join(folder, "summary.json")
    names = [n for n in sweep.run_list(size) if _DEPTH_SERIES.fullmatch(sweep.packing(n)[0])]
    if not (a.reuse and os.path.exists(summary)):
        subprocess.run([sys.executable, SWEEP, "--runs", folder, "--np", str(a.np), "--size", size, "--only", *names],
                       check=True)
    return load(summary)


def _fit(d, f):
    """Least-squares line f = a d + b and its R^2."""
    a, b = np.polyfit(d, f, 1)
    resid = f - (a * d + b)
    return a, b, 1.0 - float(resid @ resid) / float(((f - f.mean()) ** 2).sum())


def rows(table, s, ci):
    v = sweep.V
    if ci:
        depths = sorted({r["d_over_R"] for n, r in s.items() if n.endswith("_v0.25")})
        slow = [s[f"d{k}R_v0.25"]["fx_per_area"] for k in depths]
        ratio = float(np.mean(slow)) / UCS
        lo, hi = CI_BAND
        table.add("rock_pdc_cut (CI)", f"F_x/(w d) at {v / 2:g} m/s, mean of d = {', '.join(f'{k}R' for k in depths)}, "
                  "over the UCS", f"{ratio:.2f} ({np.mean(slow) / 1e6:.0f} MPa)", f"1 ({UCS / 1e6:.1f} MPa)",
                  f"{100 * (ratio - 1):+.0f}%", ("pass" if lo <= ratio <= hi else "FAIL") + f" ({lo:g}-{hi:g})", True)
        for k in depths:
            r = s[f"d{k}R_v0.25"]
            table.add("rock_pdc_cut (CI)", f"d = {k}R, {v / 2:g} m/s: F_x/(w d), specific energy, F_z/F_x",
                      f"{r['fx_per_area'] / 1e6:.0f} MPa, {r['specific_energy'] / 1e6:.0f} MPa, {r['fz'] / r['fx']:.2f}",
                      "-", "-", "reported", False)
        return
    s = packing_means(s)
    # The depths of the depth series (any subset of the sweep: the rows of a series or a
    # depth that was not run are left out).
    depths = sorted({r["d_over_R"] for n, r in s.items() if _DEPTH_SERIES.fullmatch(n)})
    for k in depths:
        at = sorted((u, s[f"d{k}R{key}"]["fx_per_area"], label + _packings(s[f"d{k}R{key}"]))
                    for key, u, label in SPEEDS if f"d{k}R{key}" in s)
        u0, slow, label0 = at[0]
        slowest_only = len(at) == 1 and u0 < sweep.V
        err, verdict = _within(slow, UCS, 0.25) if len(at) > 1 or slowest_only else ("-", "reported")
        table.add("rock_pdc_cut", f"d = {k}R: F_x/(w d) at the slowest speed vs UCS (faster cuts in brackets)",
                  f"{slow / 1e6:.0f} MPa at {label0}" + "".join(f" ({f / 1e6:.0f} at {u:g})" for u, f, _ in at[1:]),
                  f"{UCS / 1e6:.1f} MPa", err, verdict + (" (25%)" if verdict != "reported" else ""), False)
    speeds = sorted((r["speed"], r["fx_per_area"]) for n, r in s.items() if n.startswith("d10R_v") or n == "d10R")
    if len(speeds) >= 3:
        table.add("rock_pdc_cut", "d = 10R: F_x/(w d) at " + ", ".join(f"{u:g}" for u, _ in speeds) + " m/s",
                  " / ".join(f"{f / 1e6:.0f}" for _, f in speeds) + " MPa", "speed-independent (quasi-static)", "-",
                  "reported", False)
    zeta_ref = math.tan(math.radians(RAKE) + math.atan(MU_STEEL))
    for k in (k for k in depths if f"d{k}R" in s):
        r = s[f"d{k}R"]
        table.add("rock_pdc_cut", f"d = {k}R, {v:g} m/s: F_z/F_x vs zeta = tan(rake + atan mu)", f"{r['fz'] / r['fx']:.2f}",
                  f"{zeta_ref:.2f}", f"{100 * (r['fz'] / r['fx'] / zeta_ref - 1):+.0f}%", "reported", False)
    for key, u, label in SPEEDS:
        ks = [k for k in depths if k < SEED_TRANSITION and f"d{k}R{key}" in s]
        if len(ks) < 3:
            continue
        d = np.array(ks, float) * sweep.R
        a, b, r2 = _fit(d, np.array([s[f"d{k}R{key}"]["fx"] for k in ks]))
        if any(s[f"d{k}R{key}"].get("packings", 1) > 1 for k in ks):
            label += " (the means over the packings run)"
        table.add("rock_pdc_cut", f"F_x vs d, {label}, d = {ks[0]}R-{ks[-1]}R: R^2 of the line (intercept {b:.0f} N)",
                  f"{r2:.3f}", "> 0.98", f"{r2 - 0.98:+.3f}", "pass" if r2 > 0.98 else "FAIL", False)
        err, verdict = _within(a / sweep.PERIOD, UCS, 0.25)
        table.add("rock_pdc_cut", f"F_x vs d, {label}, d = {ks[0]}R-{ks[-1]}R: the line's slope over w vs UCS",
                  f"{a / sweep.PERIOD / 1e6:.0f} MPa", f"{UCS / 1e6:.1f} MPa", err, verdict + " (25%)", False)
    at_v = [k for k in depths if f"d{k}R" in s]
    per_area = [s[f"d{k}R"]["fx_per_area"] for k in at_v]
    past = [k for i, k in enumerate(at_v) if i >= 2 and per_area[i] < (1 - DROP) * np.mean(per_area[:i])]
    if len(at_v) >= 3:
        table.add("rock_pdc_cut", f"transition depth ({v:g} m/s): first d whose F_x/(w d) falls {100 * DROP:.0f}% "
                  "below the shallower cuts' mean", f"{past[0]}R" if past else f"> {at_v[-1]}R",
                  f"{SEED_TRANSITION}R (seed, PFC2D)", "-",
                  "reported" + ("" if past or at_v[-1] >= SEED_TRANSITION else " (sweep ends before 33R)"), False)
    wet, dry = s.get("d10R_5MPa"), s.get("d10R")
    if wet and dry:
        table.add("rock_pdc_cut", f"d = 10R, {v:g} m/s: 5 MPa of water (500 m) over dry: -F_x, cracks per mm",
                  f"{wet['fx'] / dry['fx']:.2f}, {wet['cracks_per_mm'] / dry['cracks_per_mm']:.2f}",
                  "> 1 (seed: larger force, more cracks)", "-", "reported", False)


def packing_means(s):
    """The sweep's runs with each cut's runs on other packings (sweep.packing) averaged into
    it: -F_x, F_z and what is per area or per mm. 'packings' counts them."""
    groups = {}
    for name, r in s.items():
        groups.setdefault(sweep.packing(name)[0], []).append(r)
    out = {}
    for name, rs in groups.items():
        out[name] = dict(rs[0], packings=len(rs))
        for k in ("fx", "fz", "fx_per_area", "specific_energy", "cracks_per_mm"):
            out[name][k] = float(np.mean([r[k] for r in rs]))
    return out


def _packings(r):
    return f" (mean of {r['packings']} packings)" if r.get("packings", 1) > 1 else ""


def _within(value, ref, tol):
    err = value / ref - 1.0
    return f"{100 * err:+.0f}%", "pass" if abs(err) <= tol else "FAIL"
