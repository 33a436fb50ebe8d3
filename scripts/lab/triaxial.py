"""Triaxial compression for the virtual lab (`lab.py triaxial`).

The 10 x 10 x 20 mm prism of the UCS test stands between two steel platens (z) and four
frictionless lateral walls (membranes, x and y), all six servo walls (walls[].servo):

1. isotropic phase: every wall holds the confining stress sigma3 on the area between the
   walls beside it (servo.area_from), in chunks of ISO_STEPS steps (kerf restarts) until
   all six walls are within ISO_TOL of sigma3 (a soft sand compacts for longer than a
   rock);
2. axial phase: a restart with the platens' servo ended at that time (servo.until): the
   top platen moves down at --speed while the lateral walls go on holding sigma3 on the
   current area (their areas follow the platens' gap and the other pair's gap at any
   strain).

Per confinement: sigma1 = platen force / current area (peak: the first peak, before sigma1
falls by PEAK_DROP, as brittle rock fails; else the maximum), sigma3 measured on the lateral
walls (mean of four), q = sigma1 - sigma3, axial strain from the platen gap and volumetric
strain from the six wall gaps, both from the end of the isotropic phase. With two or more
confinements the peaks are fitted with the Mohr-Coulomb envelope sigma1 = q_u + N sigma3,
N = (1 + sin phi) / (1 - sin phi), q_u = 2 c cos phi / (1 - sin phi).
"""
import math
import os
import time

import numpy as np

import lab

# Frictionless lateral walls: a membrane does not shear the specimen's sides.
MEMBRANE = dict(lab.STEEL, friction=0.0)
ISO_STEPS = 2000          # isotropic phase chunk (a rock settles in 2-4 chunks)
ISO_MAX_STEPS = 40000     # the isotropic phase gives up (with a warning) after this
ISO_TOL = 0.01            # every wall within 1% of sigma3 over the last chunk's last quarter
OPEN_END = 1.0e3          # servo.until while the isotropic phase runs [s] (never reached)
SERVO_SPEED_FACTOR = 2.0  # lateral walls may move at up to this times the platen speed
LATERAL = (("x0", 0, +1), ("x1", 0, -1), ("y0", 1, +1), ("y1", 1, -1))


def extents(spec):
    """Lowest and highest particle surface along x, y, z: where the walls touch."""
    return (spec[:, :3] - spec[:, 3:4]).min(axis=0), (spec[:, :3] + spec[:, 3:4]).max(axis=0)


def make_deck(rock, mats, bonds, spec_file, spec, sigma3, speed, until):
    """Six servo walls round the prism; the platens' servo ends at `until` [s]."""
    lo, hi = extents(spec)
    materials = dict(mats)
    materials.setdefault("steel", lab.STEEL)
    materials.setdefault("membrane", MEMBRANE)
    vmax = SERVO_SPEED_FACTOR * speed
    walls = []
    others = {"x": ["y0", "y1", "bottom", "top"], "y": ["x0", "x1", "bottom", "top"]}
    for name, axis, sign in LATERAL:
        point, normal = [0.0, 0.0, 0.0], [0, 0, 0]
        point[axis] = float(lo[axis] if sign > 0 else hi[axis])
        normal[axis] = sign
        walls.append({"type": "plane", "name": name, "point": point, "normal": normal, "material": "membrane",
                      "servo": {"stress": float(sigma3), "area_from": others[name[0]], "max_speed": vmax}})
    for name, z, sign, v in (("bottom", lo[2], +1, 0.0), ("top", hi[2], -1, -speed)):
        walls.append({"type": "plane", "name": name, "point": [0.0, 0.0, float(z)], "normal": [0, 0, sign],
                      "material": "steel", "velocity": [0, 0, v],
                      "servo": {"stress": float(sigma3), "area_from": ["x0", "x1", "y0", "y1"],
                                "max_speed": vmax, "until": float(until)}})
    deck = {
        "name": "lab_triaxial",
        "domain": {"lo": (lo - 0.003).tolist(), "hi": (hi + 0.003).tolist()},
        "gravity": [0, 0, 0],
        "time": {"steps": 1, "local_damping": 0.7},
        "materials": materials,
        "particles": {"source": "file", "file": os.path.abspath(spec_file), "material": rock},
        "walls": walls,
        "output": {"series_interval": 1, "checkpoint_interval": 0, "checkpoint_keep": 2, "progress_seconds": 0},
        "guards": {"max_speed": 500.0, "max_overlap": 0.3},
    }
    if lab.bonded(bonds):
        deck["bonds"] = bonds
    return deck


def run_confinement(args, rock, mats, bonds, spec, sigma3, work):
    """One triaxial run into `work`: deck sized from kerf's time step, run, analysed."""
    os.makedirs(work, exist_ok=True)
    spec_file = os.path.join(work, "specimen.csv")
    lab.save_specimen(spec, spec_file)
    lo, hi = extents(spec)
    length = float(hi[2] - lo[2])
    deck = make_deck(rock, mats, bonds, spec_file, spec, sigma3, args.speed, OPEN_END)
    dt = lab.probe_dt(args.kerf, deck, work)
    axial_steps = int(math.ceil(args.strain * length / args.speed / dt))
    # Rows about as dense in both phases: the series interval from a typical total.
    deck["output"]["series_interval"] = max(1, (4 * ISO_STEPS + axial_steps) // lab.SERIES_ROWS)
    path = os.path.join(work, "deck.yaml")
    out = os.path.join(work, "run")
    t0 = time.time()
    iso, converged = 0, False
    while not converged and iso < ISO_MAX_STEPS:
        iso += ISO_STEPS
        deck["time"]["steps"] = iso
        lab.write_yaml(deck, path)
        lab.run_kerf(args.kerf, path, out, restart=iso > ISO_STEPS)
        converged = isotropic_converged(lab.read_series(out), sigma3, iso - ISO_STEPS)
    if not converged:
        print(f"warning: sigma3 {sigma3:g} Pa: the walls did not settle within {ISO_TOL * 100:g}% in "
              f"{iso} steps; loading anyway")
    until = iso * dt
    for w in deck["walls"][4:]:
        w["servo"]["until"] = until
    steps = iso + axial_steps
    deck["time"]["steps"] = steps
    lab.write_yaml(deck, path)
    lab.run_kerf(args.kerf, path, out, restart=True)
    res = analyse(lab.read_series(out), lo, hi, sigma3, until)
    res.update({"sigma3_target": float(sigma3), "steps": steps, "dt": dt, "iso_steps": iso,
                "iso_converged": converged,
                "wall_seconds": time.time() - t0, "particles": int(len(spec)), "length": length,
                "speed": args.speed})
    if lab.bonded(bonds):
        res.update(lab.crack_pattern(out))
    return res


def wall_stresses(s):
    """Normal stress [Pa] on each wall from series.csv (force along its inward normal / area)."""
    out = {}
    for name, axis, sign in LATERAL:
        out[name] = -sign * s[f"{name}_f{'xyz'[axis]}"] / s[f"{name}_area"]
    out["bottom"] = -s["bottom_fz"] / s["bottom_area"]
    out["top"] = s["top_fz"] / s["top_area"]
    return out


def isotropic_converged(s, sigma3, since_step):
    """All six walls within ISO_TOL of sigma3 over the last quarter of the last chunk."""
    rows = s["step"] > since_step
    if rows.sum() < 4:
        return False
    last = np.flatnonzero(rows)[-max(1, rows.sum() // 4):]
    return all(np.all(np.abs(v[last] / sigma3 - 1.0) <= ISO_TOL) for v in wall_stresses(s).values())


PEAK_DROP = 0.2  # a fall of sigma1 by this fraction below its maximum so far is failure


def first_peak(sig1, start):
    """Row of the peak strength: the maximum of sigma1 before it first falls by PEAK_DROP
    below its running maximum (brittle failure: what follows is crushed rock reloading),
    else the maximum of the whole axial phase (a hardening sand)."""
    running = np.maximum.accumulate(sig1[start:])
    failed = np.flatnonzero(sig1[start:] < (1.0 - PEAK_DROP) * running)
    end = failed[0] if len(failed) else len(running)
    return start + int(np.argmax(sig1[start:start + end]))


def analyse(s, lo, hi, sigma3, until):
    """Stresses and strains of a run from series.csv (wall forces, offsets and areas)."""
    gap = {}
    for axis, (a, b) in enumerate((("x0", "x1"), ("y0", "y1"), ("bottom", "top"))):
        d = "xyz"[axis]
        gap[d] = (hi[axis] + s[f"{b}_d{d}"]) - (lo[axis] + s[f"{a}_d{d}"])
    ws = wall_stresses(s)
    lateral = [ws[name] for name, _, _ in LATERAL]
    sig3 = np.mean(lateral, axis=0)
    sig1 = 0.5 * (ws["top"] + ws["bottom"])
    # The isotropic state: the last row whose steps all lie in the isotropic phase (the next
    # one, a series interval later, already has the platens moving).
    iso = int(np.flatnonzero(s["time"] <= until * (1.0 + 1e-12))[-1])
    vol = gap["x"] * gap["y"] * gap["z"]
    eps_a = 1.0 - gap["z"] / gap["z"][iso]
    eps_v = 1.0 - vol / vol[iso]
    ax = np.arange(len(sig1)) >= iso
    ipk = first_peak(sig1, iso)
    upto = ax & (np.arange(len(sig1)) <= ipk)
    dev = np.abs(np.asarray(lateral)[:, upto] / sigma3 - 1.0)
    return {"test": "triaxial", "sigma1_peak": float(sig1[ipk]), "sigma3_at_peak": float(sig3[ipk]),
            "q_peak": float(sig1[ipk] - sig3[ipk]), "axial_strain_at_peak": float(eps_a[ipk]),
            "volumetric_strain_at_peak": float(eps_v[ipk]),
            "sigma3_mean_to_peak": float(np.mean(sig3[upto])),
            "sigma3_max_deviation_to_peak": float(dev.max()),
            "isotropic_sigma1": float(sig1[iso]), "isotropic_sigma3": float(sig3[iso]),
            "peak_reached": bool(ipk < len(sig1) - 5),
            "curve": {"axial_strain": eps_a[ax], "sigma1": sig1[ax], "sigma3": sig3[ax],
                      "q": (sig1 - sig3)[ax], "volumetric_strain": eps_v[ax]}}


def mohr_coulomb(sigma3, sigma1):
    """Least-squares sigma1 = q_u + N sigma3: friction angle [deg] and cohesion [Pa]."""
    N, q_u = np.polyfit(np.asarray(sigma3, float), np.asarray(sigma1, float), 1)
    out = {"N": float(N), "q_u": float(q_u)}
    if N > 1.0:
        sphi = (N - 1.0) / (N + 1.0)
        phi = math.asin(sphi)
        out.update({"friction_angle": math.degrees(phi), "cohesion": q_u * (1.0 - sphi) / (2.0 * math.cos(phi))})
    else:
        out.update({"friction_angle": float("nan"), "cohesion": float("nan")})
    return out


def plot(path, runs, fit):
    fig, axs = lab.figure(3, (13, 4))
    for r in runs:
        c = r["curve"]
        label = f"sigma3 {r['sigma3_target'] / 1e6:g} MPa"
        axs[0].plot(c["axial_strain"] * 1e3, c["q"] / 1e6, label=label)
        axs[1].plot(c["axial_strain"] * 1e3, c["volumetric_strain"] * 1e3, label=label)
    axs[0].set_xlabel("axial strain [1e-3]")
    axs[0].set_ylabel("q = sigma1 - sigma3 [MPa]")
    axs[1].set_xlabel("axial strain [1e-3]")
    axs[1].set_ylabel("volumetric strain [1e-3] (compression > 0)")
    s3 = np.array([r["sigma3_at_peak"] for r in runs])
    s1 = np.array([r["sigma1_peak"] for r in runs])
    axs[2].plot(s3 / 1e6, s1 / 1e6, "ko", label="peaks")
    title = "peaks"
    if fit is not None:
        x = np.linspace(0.0, 1.1 * s3.max(), 20)
        axs[2].plot(x / 1e6, (fit["q_u"] + fit["N"] * x) / 1e6, "r-", label="Mohr-Coulomb fit")
        title = f"phi {fit['friction_angle']:.1f} deg, c {fit['cohesion'] / 1e6:.2f} MPa"
    axs[2].set_xlabel("sigma3 [MPa]")
    axs[2].set_ylabel("sigma1 at peak [MPa]")
    axs[2].set_title(title)
    lab.save_figure(fig, axs, path)


def triaxial_test(args, rock, mats, bonds, bed):
    """Triaxial runs at each confinement, their curves, the Mohr-Coulomb fit."""
    spec = lab.cut_prism(bed, lab.PRISM["width"], lab.PRISM["height"], args.shift, flat_sides=True)
    runs = []
    for k, sigma3 in enumerate(args.confinement):
        runs.append(run_confinement(args, rock, mats, bonds, spec, sigma3,
                                    os.path.join(args.out, f"c{k}_{sigma3:g}")))
    cols = []
    for r in runs:
        c = r["curve"]
        cols.append(np.column_stack([np.full(len(c["q"]), r["sigma3_target"]), c["axial_strain"], c["sigma1"],
                                     c["sigma3"], c["q"], c["volumetric_strain"]]))
    np.savetxt(os.path.join(args.out, "curve.csv"), np.vstack(cols), delimiter=",", comments="",
               header="confinement,axial_strain,sigma1,sigma3,q,volumetric_strain")
    fit = mohr_coulomb([r["sigma3_at_peak"] for r in runs], [r["sigma1_peak"] for r in runs]) \
        if len(runs) >= 2 else None
    plot(os.path.join(args.out, "curve.png"), runs, fit)
    for r in runs:
        del r["curve"]
    res = {"test": "triaxial", "runs": runs, "particles": runs[0]["particles"],
           "wall_seconds": sum(r["wall_seconds"] for r in runs), "speed": args.speed}
    if fit is not None:
        res["fit"] = fit
    res["bond_friction_angle"] = float(bonds.get("friction_angle", 0.0)) if lab.bonded(bonds) else None
    return res


def report(res):
    for r in res["runs"]:
        print(f"sigma3 {r['sigma3_target'] / 1e6:g} MPa: peak sigma1 {r['sigma1_peak'] / 1e6:.4g} MPa, "
              f"q {r['q_peak'] / 1e6:.4g} MPa at axial strain {r['axial_strain_at_peak'] * 1e3:.3g}e-3 "
              f"(volumetric {r['volumetric_strain_at_peak'] * 1e3:.3g}e-3); confinement held "
              f"{r['sigma3_mean_to_peak'] / 1e6:.4g} MPa (walls within "
              f"{r['sigma3_max_deviation_to_peak'] * 100:.2g}%) up to the peak; {r['wall_seconds']:.0f} s")
        if not r["peak_reached"]:
            print(f"warning: sigma3 {r['sigma3_target'] / 1e6:g} MPa: the peak is at the end of the run: "
                  "raise --strain")
    if "fit" in res:
        f = res["fit"]
        print(f"Mohr-Coulomb fit sigma1 = {f['q_u'] / 1e6:.4g} MPa + {f['N']:.4g} sigma3: "
              f"friction angle {f['friction_angle']:.3g} deg, cohesion {f['cohesion'] / 1e6:.4g} MPa")
    else:
        print("one confinement: give two or more (--confinement a,b) for friction angle and cohesion")

