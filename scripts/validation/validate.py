#!/usr/bin/env python3
"""Validation of the cutting cases against theory: runs the cases, compares, and writes
the table of doc/validation.md (one row per comparison: case, quantity, kerf value,
reference value, error, verdict).

    validate.py [--size full|ci] [--runs out/validation] [--np 2] [--doc doc/validation.md]
                [--reuse] [--cases sand rock]

--size full runs the cases at their default resolution (about 4 hours on 2 cores, 80 min
of it the quasi-static rock cuts, 70 min the sand's two extra packings and half-depth
cuts) and, with --doc, rewrites that page. --size ci runs
the CI-sized versions (a small bed, a short cut; about 2 min). Either way the exit code
is 1 if a ratio test fails: the speed doubling of the non-cavitating force and (full
size) its growth with the cut depth squared, the speed
independence and head scaling of the cavitating force. The comparisons with the
formulas' absolute values are reported with their verdicts; at CI size they are reported
only (the small bed is far from the formulas' steady cut). --reuse takes the runs
already in RUNS (their summary.json). --set KEY=VALUE (repeatable) passes a deck override
to every sand run. --cases picks the cases' rows (default all): sand
(cases/sand_blade; RUNS/sand_blade, at full size also RUNS/sand_blade_s11 and _s12, the
other packings, and RUNS/sand_blade*_h10, the half-depth cuts), rock (cases/rock_pdc_cut/sweep.py,
RUNS/rock_pdc_cut), clay (cases/clay_blade/cohesive.yaml, RUNS/clay_blade/cohesive; full
size only). With --doc and only some --cases, the page keeps the other cases' rows from
its current version, and its stamp says which rows were made when.
"""
import argparse
import datetime
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import cut_runs  # noqa: E402
import miedema  # noqa: E402
import clay  # noqa: E402
import rock  # noqa: E402
import dilatancy  # noqa: E402

SAND_DECK = os.path.join(ROOT, "cases", "sand_blade", "case.yaml")
# sand_blade geometry and grains (case.yaml, cases/lab/README.md for phi).
ALPHA, DELTA, WIDTH, BLADE = 60.0, math.degrees(math.atan(0.4)), 0.03, 0.040
PHI = 19.7  # the sand's friction angle from lab.py triaxial (cases/lab/README.md)
MU_W = 1.0e-3  # water viscosity [Pa s] (kerf's default fluid.viscosity)
N_I = 0.378  # the settled bed's interior porosity (kerf prepare)
N_MAX = 0.45  # assumed porosity of the dilated shear zone (the rows set the measured one beside it)


def kozeny_carman(n, d):
    return d * d * n ** 3 / (180.0 * (1.0 - n) ** 2)

# The CI size: a 40 mm long, 10 mm wide bed of the same grains, 25 mm high, cut 10 mm
# deep over 12 mm of travel.
CI_SETS = {
    "domain.lo": "[-0.04, 0, 0]", "domain.hi": "[0.04, 0.01, 0.045]",
    "particles.generate.region_hi": "[0.04, 0.01, 0.025]", "particles.generate.settle_time": 0.02,
    "walls[1].point": "[0.04, 0, 0]", "tools[0].edge": "[-0.001, 0.005, 0.015]", "tools[0].width": 0.012,
    "tools[0].height": 0.02, "output.series_interval": 20,
    # A quarter of the permeability keeps v h_i / kappa, the pore pressure's scale, at the
    # full case's value for half its cut depth.
    "fluid.permeability_diameter": 0.1e-3, "fluid.coupling_interval": 4,
    # Stiffer grains: grains the water throws off the small bed must not overlap past the guard.
    "materials.sand.youngs_modulus": 2.0e8,
}
SIZES = {
    # 40 mm of travel: the wet force rises over the first 20-25 mm (cases/sand_blade/README.md).
    # Two more packings (particles.generate.seed), all heads: one bed's second-half means
    # scatter by 5-10%, too much for the cavitating speed slope's +- 0.1.
    "full": {"sets": {}, "travel": 0.04, "h_i": 0.020, "z_top": 0.07, "z_cut": 0.035, "heads": ["real", "50", "400"],
             "speeds": [0.2, 0.4], "blade": BLADE, "width": WIDTH, "perm_d": 0.2e-3,
             "packings": [11, 12], "packing_heads": ["real", "50", "400"],
             # Half the cut depth (the blade halved too: the same h_b / h_i) at the faster
             # speed, real atmosphere, on every packing: the depth scaling's h_i^2.
             "depth": {"h_i": 0.010, "z_cut": 0.040, "speeds": [0.4], "heads": ["real"], "suffix": "_h10",
                       "packings": True,
                       "sets": {"tools[0].edge": "[-0.001, 0.015, 0.035]", "tools[0].height": 0.02}},
             # Twice the faster speed under the cavitating heads, the case's bed only: does
             # the cavitating force stay independent of the speed past the pair above?
             "fast": {"speeds": [0.8], "heads": ["50", "400"], "suffix": "_v08", "packings": False}},
    "ci": {"sets": CI_SETS, "travel": 0.012, "h_i": 0.010, "z_top": 0.045, "z_cut": 0.020, "heads": ["real", "50", "1000"],
           "speeds": [0.4, 0.8], "blade": 0.02, "width": 0.01, "perm_d": 0.1e-3},
}


def sand_runs(a, size, variant=None):
    """The sweeps' runs, one dict a packing: the case's own bed (RUNS/sand_blade) first,
    then the extra packings (RUNS/sand_blade_s<seed>). variant: a size's "depth" or
    "fast" entry instead, the half-depth or the faster cuts (RUNS/sand_blade_h10,
    RUNS/sand_blade_s<seed>_h10; RUNS/sand_blade_v08), on the packings' own beds."""
    seeds = [None] + (size.get("packings", []) if variant is None or variant["packings"] else [])
    out = []
    for seed in seeds:
        name = "sand_blade" + (f"_s{seed}" if seed else "")
        folder = os.path.join(a.runs, name + (variant["suffix"] if variant else ""))
        sets = {**size["sets"], **({"particles.generate.seed": seed} if seed else {}),
                **dict(kv.split("=", 1) for kv in a.set)}
        if variant:
            speeds, heads, z_cut = variant["speeds"], variant["heads"], variant.get("z_cut", size["z_cut"])
            sets.update(variant.get("sets", {}))
        else:
            speeds, heads, z_cut = size["speeds"], size["packing_heads"] if seed else size["heads"], size["z_cut"]
        summary = os.path.join(folder, "summary.json")
        if not (a.reuse and os.path.exists(summary)):
            cmd = [sys.executable, os.path.join(ROOT, "cases", "sand_blade", "sweep.py"), "--runs", folder,
                   "--np", str(a.np), "--travel", str(size["travel"]), "--z-top", str(size["z_top"]),
                   "--z-cut", str(z_cut), "--speeds", *map(str, speeds), "--heads", *heads]
            if variant:  # the packing's own bed: the tool and its speed do not enter its preparation
                cmd += ["--bed", os.path.abspath(os.path.join(a.runs, name, "bed.h5"))]
            for k, v in sets.items():
                cmd += ["--set", f"{k}={v}"]
            subprocess.run(cmd, check=True)
        out.append(cut_runs.load(summary)["runs"])
    return out


def layer_rows(table, runs, folder, size):
    """The porosity of the cut layer and of the strip at the blade face at the end of the
    dry and the non-cavitating cuts (dilatancy.py), against the bed in situ, and the c1
    formula with the dilatancy the dry layer shows instead of the assumed one."""
    h_i, w = size["h_i"], size["width"]
    c1 = c1_terms(size)[0]
    edge, _, _, period = dilatancy.blade_frame(os.path.join(folder, next(iter(runs))))
    n_i = dilatancy.in_situ(os.path.join(folder, "bed.h5"), edge[2], period)[0]
    speeds = sorted({r["speed"] for r in runs.values()})
    base, kind = pore_reference(runs, speeds)
    for v in speeds:
        dry, wet = dry_and_wet(runs, v)
        pd, pw = (dilatancy.run_porosity(os.path.join(folder, k)) for k in (dry, wet))
        eps, k_m = dilatancy_terms(n_i, pd["layer"], size["perm_d"])
        table.add("sand_blade", f"{v:g} m/s, end of the cut: porosity of the cut layer 4-12 mm off the blade face, "
                  f"dry / non-cavitating (in situ {n_i:.3f}; the dry layer's eps {eps:.3f})",
                  f"{pd['layer']:.3f} / {pw['layer']:.3f}", f"n_max {N_MAX} (assumed above)", "-", "reported", False)
        table.add("sand_blade", f"{v:g} m/s, end of the cut: porosity 0-4 mm off the blade face, dry / non-cavitating",
                  f"{pd['face']:.3f} / {pw['face']:.3f}", "-", "-", "reported (the layer lies on the blade)", False)
        ref = miedema.non_cavitating(c1, v, eps, h_i, w, k_m)
        got = runs[wet]["fx"] - base[v]["fx"]
        table.add("sand_blade", f"non-cavitating at {v:g} m/s: F_wet - F_{kind} vs c1 with the dry layer's eps {eps:.3f}, "
                  f"k_m {k_m:.2g} m/s", f"{got:.3f} N", f"{ref:.3f} N", f"{100 * (got / ref - 1):+.0f}%",
                  "reported (eps at the end of the cut, not in the shear zone)", False)


def shear_zone_rows(table, packings, folders, size):
    """The porosity of the shear zone (the wedge behind the shear plane, dilatancy.py) at the
    end of the dry and the non-cavitating cuts of every packing, against the settled bed in
    the same band of heights, and the c1 formula with that dilatancy: Miedema's eps is the
    shear zone's, which the layer on the face (layer_rows) need not keep."""
    h_i, w = size["h_i"], size["width"]
    c1 = c1_terms(size)[0]
    speeds = sorted({r["speed"] for r in packings[0].values()})
    for v in speeds:
        each = []
        for runs, folder in zip(packings, folders):
            dry, wet = dry_and_wet(runs, v)
            edge, _, _, period = dilatancy.blade_frame(os.path.join(folder, dry))
            n_i = dilatancy.in_situ_band(os.path.join(folder, "bed.h5"), edge[2], period)
            n_d, n_w = (dilatancy.shear_zone(os.path.join(folder, k)) for k in (dry, wet))
            eps, k_m = dilatancy_terms(n_i, n_d, size["perm_d"])
            base, kind = pore_reference(runs, speeds)
            each.append({"n_i": n_i, "dry": n_d, "wet": n_w, "eps": eps,
                         "ref": miedema.non_cavitating(c1, v, eps, h_i, w, k_m), "got": runs[wet]["fx"] - base[v]["fx"]})
        n = len(each)
        mean = {key: sum(e[key] for e in each) / n for key in each[0]}
        se = math.sqrt(sum((e["got"] - mean["got"]) ** 2 for e in each) / (n - 1) / n) if n > 1 else math.nan
        beds = f" ({n} packings)" if n > 1 else ""
        table.add("sand_blade", f"{v:g} m/s, end of the cut: porosity of the shear zone (4-16 mm ahead of the "
                  f"cutting edge, 4-14 mm above it), dry / non-cavitating (in situ in that band {mean['n_i']:.3f}; "
                  f"the dry shear zone's eps {mean['eps']:.3f}){beds}", f"{mean['dry']:.3f} / {mean['wet']:.3f}",
                  f"n_max {N_MAX} (assumed above)", "-", "reported", False)
        table.add("sand_blade", f"non-cavitating at {v:g} m/s: F_wet - F_{kind} vs c1 with the dry shear zone's eps "
                  f"{mean['eps']:.3f}{beds}", f"{mean['got']:.3f}{pm(se)} N", f"{mean['ref']:.3f} N",
                  f"{100 * (mean['got'] / mean['ref'] - 1):+.0f}%", "reported (eps of the dry cut's shear zone)", False)


class Table:
    def __init__(self):
        self.rows, self.failed = [], []

    def add(self, case, quantity, kerf, reference, error, verdict, enforced):
        self.rows.append((case, quantity, kerf, reference, error, verdict))
        if enforced and verdict.startswith("FAIL"):
            self.failed.append(f"{case}: {quantity}")

    def markdown(self):
        out = ["| case | quantity | kerf | reference | error | verdict |", "|---|---|---|---|---|---|"]
        out += ["| " + " | ".join(r) + " |" for r in self.rows]
        return "\n".join(out)


CASES = ["sand", "rock", "clay"]
CASE_OF_ROW = {"sand": "sand_blade", "rock": "rock_pdc_cut", "clay": "clay_blade"}


def row_group(row):
    """The --cases name of a table row ("clay_blade (adhesive)" is clay)."""
    name = row[0].split(" (")[0]
    return next((c for c, n in CASE_OF_ROW.items() if n == name), None)


def kept_part(doc, cases):
    """From an existing page: the rows of the cases not in `cases`, and for each case the
    provenance line of its rows ("generated by ...")."""
    rows, made = [], {}
    if not os.path.exists(doc):
        return rows, made
    with open(doc) as f:
        lines = f.read().split("\n")
    results = lines[lines.index("## Results") + 1:] if "## Results" in lines else []
    for line in results:
        if line.startswith("## "):
            break
        if line.startswith("Generated by "):  # one run of the script made every row
            made = {c: line[len("Generated by "):].rstrip(".") for c in CASES}
        elif line.startswith("- ") and " rows: generated by " in line:
            names, how = line[2:].split(" rows: generated by ", 1)
            for c in CASES:
                if CASE_OF_ROW[c] in names.split(", "):
                    made[c] = how.rstrip(".")
        elif line.startswith("| ") and not line.startswith("| case |"):
            row = tuple(x.strip() for x in line.strip().strip("|").split("|"))
            if row_group(row) not in cases:
                rows.append(row)
    return rows, made


def pm(se):
    """"+- SE" for the kerf column ("" where the runs were too short for blocks)."""
    return f" +- {se:.2g}" if math.isfinite(se) else ""


def within(value, ref, tol):
    err = value / ref - 1.0
    return f"{100 * err:+.0f}%", "pass" if abs(err) <= tol else "FAIL"


def water(r):
    """A run's water: dry, drained (buoyancy only) or darcy (summaries before the drained
    runs have no "water": dry is the run without a head)."""
    return r.get("water", "dry" if r["head"] is None else "darcy")


def pore_reference(runs, speeds):
    """The runs the pore part is measured from, by speed, and their name: the drained runs
    (the submerged layer without under-pressure, Miedema's G the buoyant weight), or the
    dry ones for a sweep without them (then the pore part also holds the buoyancy)."""
    for kind in ("drained", "dry"):
        ref = {r["speed"]: r for r in runs.values() if water(r) == kind}
        if all(v in ref for v in speeds):
            return ref, kind
    raise RuntimeError("the sweep has neither drained nor dry runs at every speed")


def pooled_pore_parts(packings, speeds, kind):
    """The pore part (wet minus the reference run of the same speed and bed) of every
    (speed, head), averaged over the packings that ran it: the mean, its standard error
    (the runs' block errors; the packings are independent), the packings' count and each
    packing's own value."""
    each = {}
    for runs in packings:
        base, k = pore_reference(runs, speeds)
        if k != kind:
            continue
        for r in runs.values():
            if water(r) == "darcy":
                b = base[r["speed"]]
                each.setdefault((r["speed"], r["head"]), []).append(
                    (r["fx"] - b["fx"], math.hypot(r.get("fx_se", math.nan), b.get("fx_se", math.nan))))
    pore = {k: sum(x for x, _ in xs) / len(xs) for k, xs in each.items()}
    se = {k: math.sqrt(sum(e * e for _, e in xs)) / len(xs) for k, xs in each.items()}
    return pore, se, {k: len(xs) for k, xs in each.items()}, {k: [x for x, _ in xs] for k, xs in each.items()}


def log_slope(x1, f1, x2, f2, e1=math.nan, e2=math.nan):
    """The log-log slope of f from (x1, f1) to (x2, f2) and its standard error from those
    of f1 and f2 (relative errors in quadrature); nan where a value is not positive."""
    if f1 <= 0 or f2 <= 0:
        return math.nan, math.nan
    ln = math.log(x2 / x1)
    return math.log(f2 / f1) / ln, math.hypot(e1 / f1, e2 / f2) / ln


def dilatancy_terms(n_i, n_max, perm_d):
    """Miedema's dilatancy eps from the porosity in situ and dilated, and the mean
    permeability k_m [m/s] of the two (Kozeny-Carman at the permeability diameter)."""
    eps = (n_max - n_i) / (1.0 - n_max)
    k_m = 0.5 * (kozeny_carman(n_i, perm_d) + kozeny_carman(n_max, perm_d)) * miedema.RHO_W * miedema.G / MU_W
    return eps, k_m


def c1_terms(size):
    """Miedema's c1 for the case's 60 deg blade at its h_b / h_i (the same at half depth:
    the blade is scaled alike), the assumed dilatancy eps and the mean permeability k_m
    [m/s] (References and assumptions)."""
    c1 = miedema.c1_alpha60(PHI, DELTA, size["blade"] * math.sin(math.radians(ALPHA)) / size["h_i"])
    return (c1, *dilatancy_terms(N_I, N_MAX, size["perm_d"]))


def dry_and_wet(runs, v):
    """The dry run and the non-cavitating (real-atmosphere) wet run at speed v."""
    real = max(r["head"] for r in runs.values() if water(r) == "darcy")
    dry = next(k for k, r in runs.items() if r["speed"] == v and water(r) == "dry")
    wet = next(k for k, r in runs.items() if r["speed"] == v and water(r) == "darcy" and r["head"] == real)
    return dry, wet


def fast_rows(table, runs, fast):
    """Reported: the cavitating pore part's speed slope from the faster speed of the
    sweep to the fast runs' speed, on the case's own bed."""
    both = {**runs, **{"fast_" + k: r for k, r in fast.items()}}
    speeds = sorted({r["speed"] for r in both.values()})
    v1, v2 = max(r["speed"] for r in runs.values()), speeds[-1]
    kind = pore_reference(both, speeds)[1]
    pore, se, _, _ = pooled_pore_parts([both], speeds, kind)
    for h in sorted({r["head"] for r in fast.values() if water(r) == "darcy"}):
        f2 = pore[(v2, h)]
        sl, sl_se = log_slope(v1, pore[(v1, h)], v2, f2, se[(v1, h)], se[(v2, h)])
        table.add("sand_blade", f"cavitating, head {h:.0f} Pa: speed slope of F_wet - F_{kind} ({v1:g} to {v2:g} "
                  f"m/s, the case's bed; {v2:g} m/s: {f2:.3f}{pm(se[(v2, h)])} N)", f"{sl:.2f}{pm(sl_se)}", "0",
                  f"{sl:+.2f}", ("pass" if abs(sl) <= 0.1 else "FAIL") + " (+-0.1), reported", False)


def depth_rows(table, packings, shallow, size):
    """Non-cavitating (real atmosphere): the pore part against the cut depth, h_i and half
    of it with the blade scaled alike, pooled over the packings: Miedema's h_i^2 (slope 2
    +- 0.2, VALIDATION.md case 15), and the half-depth cut against c1."""
    d = size["depth"]
    h_i, h_s, w = size["h_i"], d["h_i"], size["width"]
    for v in d["speeds"]:
        parts = []
        for runs in (packings, shallow):
            kind = pore_reference(runs[0], [v])[1]
            pore, se, count, each = pooled_pore_parts(runs, [v], kind)
            real = max(k[1] for k in pore if k[0] == v)
            parts.append((pore[(v, real)], se[(v, real)], count[(v, real)], each[(v, real)], kind))
        (f1, e1, n1, x1, kind), (f2, e2, n2, x2, _) = parts
        slope, slope_se = log_slope(h_s, f2, h_i, f1, e2, e1)
        n = min(n1, n2)
        beds = f" ({n} packings)" if n > 1 else ""
        ok = abs(slope - 2.0) <= 0.2
        table.add("sand_blade", f"non-cavitating at {v:g} m/s: slope of log(F_wet - F_{kind}) vs log h_i "
                  f"({1e3 * h_s:g} to {1e3 * h_i:g} mm, blade alike){beds}", f"{slope:.2f}{pm(slope_se)}", "2",
                  f"{slope - 2:+.2f}", ("pass" if ok else "FAIL") + " (+-0.2)", True)
        if n1 == n2 and n > 1:
            each_slope = [log_slope(h_s, b, h_i, a)[0] for a, b in zip(x1, x2)]
            table.add("sand_blade", f"non-cavitating at {v:g} m/s: depth slope, each packing",
                      ", ".join(f"{x:.2f}" for x in each_slope), "2", "-", "reported", False)
        c1, eps, k_m = c1_terms(size)
        ref = miedema.non_cavitating(c1, v, eps, h_s, w, k_m)
        err, verdict = within(f2, ref, 0.3)
        table.add("sand_blade", f"non-cavitating at {v:g} m/s, {1e3 * h_s:g} mm cut: F_wet - F_{kind} vs c1 = "
                  f"{c1:.2f}, eps {eps:.3f}{beds}", f"{f2:.3f}{pm(e2)} N", f"{ref:.3f} N", err,
                  verdict + " (30%)", False)


def marginal_rows(table, pore, pore_se, lo, hi, speeds, size, d1, part, beds, dry, base):
    """The cavitating force's growth with the head between the two scaled heads, against
    d1: the head's own coefficient, free of what does not change with the head. A scaled
    head is a few hundred pascals, as small as the cut layer's weight in water: the weight
    and the buoyancy that the grains in cavitated cells lose (vapour carries no gradient)
    sit in the pore part beside d1's term, and cancel in the difference. Reported: the
    criteria of VALIDATION.md are on the pore part itself."""
    scale = (hi - lo) * size["h_i"] * size["width"]
    for v in speeds:
        k, k_se = (pore[(v, hi)] - pore[(v, lo)]) / scale, math.hypot(pore_se[(v, hi)], pore_se[(v, lo)]) / scale
        err, verdict = within(k, d1, 0.2)
        table.add("sand_blade", f"cavitating, {v:g} m/s: growth of {part} with the head, ({hi:.0f} - {lo:.0f} Pa) "
                  f"h_i w, vs d1{beds((v, hi), (v, lo))}", f"{k:.2f}{pm(k_se)}", f"{d1:.2f}", err,
                  f"{verdict} (20%), reported", False)
        rest = pore[(v, lo)] - k * lo * size["h_i"] * size["width"]
        table.add("sand_blade", f"cavitating, {v:g} m/s: the head-independent part of {part} (at zero head on "
                  f"that line), and the layer's buoyancy in the drained cut (dry - drained, the case's bed)",
                  f"{rest:.3f} N", f"{dry[v]['fx'] - base[v]['fx']:.3f} N", "-", "reported", False)


def sand_rows(table, packings, size, ci):
    runs = packings[0]
    h_i, w = size["h_i"], size["width"]
    h_b = size["blade"] * math.sin(math.radians(ALPHA))
    speeds = sorted({r["speed"] for r in runs.values()})
    v1, v2 = speeds[0], speeds[-1]
    by = {(r["speed"], r["head"]): r for r in runs.values() if water(r) == "darcy"}
    heads = sorted({r["head"] for r in runs.values() if water(r) == "darcy"})
    dry = {r["speed"]: r for r in runs.values() if water(r) == "dry"}
    base, kind = pore_reference(runs, speeds)
    part = f"F_wet - F_{kind}"
    real = heads[-1]  # the real atmosphere: the largest head
    cav_heads = [h for h in heads if h < real]
    # Dry: the bare cut layer's weight and inertia (phi from the triaxial test).
    for v in speeds:
        fh = miedema.dry(ALPHA, PHI, DELTA, h_i, w, 2650 * 0.62, v)[0]
        err, verdict = within(dry[v]["fx"], fh, 1.0)
        table.add("sand_blade", f"dry F_h at {v:g} m/s vs weight + inertia of the cut layer",
                  f"{dry[v]['fx']:.3f} N", f"{fh:.3f} N", err, verdict + " (factor 2)", False)
    if kind == "drained":
        for v in speeds:
            fh = miedema.dry(ALPHA, PHI, DELTA, h_i, w, (2650 - 1000) * 0.62, v, rho_inertia=2650 * 0.62)[0]
            err, verdict = within(base[v]["fx"], fh, 1.0)
            table.add("sand_blade", f"drained F_h at {v:g} m/s vs buoyant weight + inertia of the cut layer "
                      f"(dry - drained {dry[v]['fx'] - base[v]['fx']:.3f} N)",
                      f"{base[v]['fx']:.3f} N", f"{fh:.3f} N", err, verdict + " (factor 2)", False)
    # The pore parts and their standard errors, over every packing that ran them.
    pore, pore_se, count, each = pooled_pore_parts(packings, speeds, kind)

    def beds(k1, k2=None):
        n = min(count[k1], count[k2 or k1])
        return f" ({n} packings)" if n > 1 else ""

    def slope_of(k1, k2):  # over the speed, from one (speed, head) to another
        return log_slope(k1[0], pore[k1], k2[0], pore[k2], pore_se[k1], pore_se[k2])

    # Non-cavitating (real atmosphere): the pore part doubles with the speed.
    slope, slope_se = slope_of((v1, real), (v2, real))
    tol = 0.5 if ci else 0.15
    ok = abs(slope - 1.0) <= tol
    table.add("sand_blade", f"non-cavitating: slope of log({part}) vs log v ({v1:g} to {v2:g} m/s)"
              f"{beds((v1, real), (v2, real))}",
              f"{slope:.2f}{pm(slope_se)}", "1", f"{slope - 1:+.2f}", ("pass" if ok else "FAIL") + f" (+-{tol:g})",
              True)
    # Against c1 (Miedema's table for 60 deg, extrapolated to phi 19.7 deg): eps from the
    # bed's porosity n_i and an assumed n_max; k_m the mean of the Kozeny-Carman
    # permeabilities at n_i and n_max, for the case's permeability diameter.
    c1, eps, k_m = c1_terms(size)
    for v in speeds:
        ref = miedema.non_cavitating(c1, v, eps, h_i, w, k_m)
        got = pore[(v, real)]
        err, verdict = within(got, ref, 0.3)
        table.add("sand_blade", f"non-cavitating at {v:g} m/s: {part} vs c1 = {c1:.2f}, eps {eps:.3f}, "
                  f"k_m {k_m:.2g} m/s{beds((v, real))}", f"{got:.3f}{pm(pore_se[(v, real)])} N", f"{ref:.3f} N", err,
                  verdict + " (30%)", False)
    for v in speeds:
        r = by[(v, real)]
        cav = " (cavitated)" if r.get("cavitated_volume", 0) > 0 else ""
        table.add("sand_blade", f"non-cavitating at {v:g} m/s: {part}, and the water's direct part{cav} "
                  "(the case's bed)",
                  f"{r['fx'] - base[v]['fx']:.3f} N ({r['water_fx']:.3f} N)", "-", "-", "reported", False)
    # Cavitating: the pore part F = d1 (head) h_i w, independent of speed, proportional
    # to the head.
    d1 = miedema.cavitating(ALPHA, PHI, DELTA, h_i, h_b, w, 0.0)[3]
    for h in cav_heads:
        for v in speeds:
            ref = d1 * h * h_i * w
            cav = "" if by[(v, h)].get("cavitated_volume", 0) > 0 else " (no cell cavitated)"
            err, verdict = within(pore[(v, h)], ref, 0.2)
            table.add("sand_blade", f"cavitating, head {h:.0f} Pa, {v:g} m/s: {part} vs d1 = {d1:.2f} "
                      f"(phi {PHI:g}){cav}{beds((v, h))}", f"{pore[(v, h)]:.3f}{pm(pore_se[(v, h)])} N",
                      f"{ref:.3f} N", err, verdict + " (20%)", False)
        sl, sl_se = slope_of((v1, h), (v2, h))
        # At CI size the cut layer spans under two fluid cells and the cavitated zone is
        # not resolved: the slope is reported there, enforced at full size only.
        table.add("sand_blade", f"cavitating, head {h:.0f} Pa: speed slope of {part} ({v1:g} to {v2:g} m/s)"
                  f"{beds((v1, h), (v2, h))}",
                  f"{sl:.2f}{pm(sl_se)}", "0", f"{sl:+.2f}",
                  ("pass" if abs(sl) <= 0.1 else "FAIL") + " (+-0.1" + (", reported only at CI size)" if ci else ")"),
                  not ci)
        if min(count[(v1, h)], count[(v2, h)]) > 1 and count[(v1, h)] == count[(v2, h)]:
            slopes = [log_slope(v1, f1, v2, f2)[0] for f1, f2 in zip(each[(v1, h)], each[(v2, h)])]
            table.add("sand_blade", f"cavitating, head {h:.0f} Pa: speed slope of {part}, each packing",
                      ", ".join(f"{x:.2f}" for x in slopes), "0", "-", "reported", False)
    if len(cav_heads) >= 2:
        lo, hi = cav_heads[0], cav_heads[-1]
        for v in speeds:
            ratio = pore[(v, hi)] / pore[(v, lo)] if pore[(v, lo)] > 0 else float("nan")
            ratio_se = abs(ratio) * math.hypot(pore_se[(v, hi)] / pore[(v, hi)], pore_se[(v, lo)] / pore[(v, lo)])
            ref = hi / lo
            # The direction, at CI size: more force at the higher head (the lower head's
            # pore part is small there, and against a dry reference below zero: the buoyancy).
            ok = pore[(v, hi)] > pore[(v, lo)] if ci else abs(ratio / ref - 1.0) <= 0.2
            # At CI size only the slower cut is enforced: at the faster one the small
            # layer's pore part nears its non-cavitating bound at the higher head.
            enforced = not ci or v == v1
            table.add("sand_blade", f"cavitating, {v:g} m/s: {part} at head {hi:.0f} Pa over head {lo:.0f} Pa"
                      f"{beds((v, hi), (v, lo))}",
                      f"{ratio:.2f}{pm(ratio_se)}" if math.isfinite(ratio) else
                      f"{pore[(v, hi)]:.3f} N over {pore[(v, lo)]:.3f} N", f"{ref:.2f}",
                      f"{100 * (ratio / ref - 1):+.0f}%" if math.isfinite(ratio) else "-",
                      ("pass" if ok else "FAIL") + ((" (grows: direction)" if enforced else " (grows, reported only)")
                                                    if ci else " (20%)"), enforced)
        if not ci:
            marginal_rows(table, pore, pore_se, lo, hi, speeds, size, d1, part, beds, dry, base)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=sorted(SIZES), default="full")
    ap.add_argument("--runs", default="out/validation")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--doc", default=None, help="write the page here (doc/validation.md)")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--cases", nargs="+", choices=CASES, default=CASES)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a deck override for every sand run (e.g. fluid.skeleton_faces=solid_weighted)")
    a = ap.parse_args()
    size = SIZES[a.size]
    table = Table()
    if "sand" in a.cases:
        packings = sand_runs(a, size)
        sand_rows(table, packings, size, a.size == "ci")
        if "depth" in size:
            depth_rows(table, packings, sand_runs(a, size, size["depth"]), size)
        if "fast" in size:
            fast_rows(table, packings[0], sand_runs(a, size, size["fast"])[0])
        if a.size == "full":
            layer_rows(table, packings[0], os.path.join(a.runs, "sand_blade"), size)
            shear_zone_rows(table, packings, [os.path.join(a.runs, "sand_blade")] +
                            [os.path.join(a.runs, f"sand_blade_s{seed}") for seed in size["packings"]], size)
    if "rock" in a.cases:
        rock.rows(table, rock.runs(a, a.size, cut_runs.load), a.size == "ci")
    if "clay" in a.cases:
        clay.rows(table, clay.runs(a, a.size, cut_runs.load), a.size == "ci")
    print(table.markdown())
    if a.doc:
        with open(os.path.join(HERE, "validation_head.md")) as f:
            head = f.read()
        commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        how = f"`scripts/validation/validate.py --size {a.size}" + (" --reuse" if a.reuse else "") + \
              ("" if set(a.cases) == set(CASES) else f" --cases {' '.join(a.cases)}") + \
              f"` on {datetime.date.today()} (commit {commit}, {a.np} rank{'s' if a.np != 1 else ''}" + \
              ("; the runs were reused, each made by the commit its run.json names)" if a.reuse else ")")
        if set(a.cases) == set(CASES):
            stamp = f"Generated by {how}."
        else:
            # The other cases' rows stay as the page had them, each group with its own line.
            kept, made = kept_part(a.doc, a.cases)
            table.rows += kept
            made.update({c: how for c in a.cases})
            groups = {}
            for c in CASES:
                if c in made:
                    groups.setdefault(made[c], []).append(CASE_OF_ROW[c])
            stamp = "\n".join(f"- {', '.join(names)} rows: generated by {h}." for h, names in groups.items())
        table.rows.sort(key=lambda r: CASES.index(row_group(r)) if row_group(r) else len(CASES))
        with open(a.doc, "w") as f:
            f.write(head.replace("@TABLE@", stamp + "\n\n" + table.markdown()))
        print(f"wrote {a.doc}")
    if table.failed:
        print("ratio tests failed:\n  " + "\n  ".join(table.failed))
        return 1
    print("all ratio tests pass")
    return 0


if __name__ == "__main__":
    sys.exit(main())
