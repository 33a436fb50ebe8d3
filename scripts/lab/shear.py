"""Interface and soil shear for the virtual lab (`lab.py shear`): a clay or sand layer on a
steel plate, or (--plate soil) sheared within itself.

What a cutting model needs of the tool side is the soil's adhesion a and its external
friction angle delta on steel (Miedema's clay and sand cutting equations). A lab measures
them in an interface direct shear test; this is its DEM form:

- the layer: grains cut from the bed, LAYER wide in x and y (the cell is periodic in both,
  so no box wall jams grains against the plate) and --layer-height thick (LAYER["height"]);
- the plate: the bottom wall, material `interface` (steel with --interface-friction); the
  grains stick to it with their own `wall_surface_energy` (and `adhesion`), which is what
  the test measures and what `calibrate.py` sets for an adhesion target;
- the platen: the top wall holds the normal stress sigma_n (servo) and grips the layer
  (friction 1 and the grains' own surface energy), so the layer cannot slip there.

1. consolidation: the platen settles to sigma_n in chunks of CONSOL_STEPS steps (kerf
   restarts) until its stress is within TOL over the last quarter of a chunk;
2. shear: a restart with the plate moving along x at --speed over --slip [m], the platen
   still holding sigma_n (it rises as the layer dilates).

Per normal stress: tau = -(the plate's force along x) / A and sigma_n = -F_z / A, A the
cell's area; the peak of tau and its sliding value, the mean over the last half of the
slip. With two or more stresses the sliding values are fitted by tau = a + sigma_n tan(delta).
Where the layer is weaker than its interface the slip goes into the layer and the fit
gives the layer's strength instead: `grip` says where it went (the lowest grains' mean
x velocity over the plate's at the end; near 0: the plate slides under the layer; near 1:
the grains ride with the plate).

With --plate soil the plate grips like the platen and both resist the grains' rolling
(SOIL_WALL_ROLLING), so the layer shears within itself (a direct simple shear of the
periodic layer) and the fit is the soil's own envelope
on horizontal planes, tau = c_h + sigma_n tan(phi_h). A triaxial's c and phi give the same
line only if the horizontal plane is the failure plane; for a layer shearing at constant
volume with principal stresses that rotate freely (Davis 1968) it is
tau = c cos(phi) + sigma_n sin(phi) instead.
"""
import glob
import math
import os
import time

import h5py
import numpy as np

import lab

LAYER = {"width": 0.010, "height": 0.006}  # the height is the default of --layer-height
CONSOL_STEPS = 2000       # consolidation chunk
CONSOL_MAX_STEPS = 40000  # the consolidation gives up (with a warning) after this
TOL = 0.01                # the platen within 1% of sigma_n over the last quarter of a chunk
SERVO_MAX_SPEED = 0.05    # [m/s], the platen's fastest approach
SLIDING = 0.5             # the sliding value: mean over this last fraction of the slip
GRIP_SLIDES = 0.5         # grip below this: the plate slides under the layer
PLATEN = dict(lab.STEEL, friction=1.0)
INTERFACE_FRICTION = 0.364  # the plate's default: tan 20 deg, clay_blade's steel
SOIL_WALL_ROLLING = 1.0     # --plate soil: the walls' rolling friction against the grains


def cut_layer(bed, shift, height):
    """Grains of a block LAYER["width"] wide and `height` thick at the specimen centre; the x and y faces are the
    periodic cell's, so grains crossing them are dropped (a seam as loose as the bed's
    surface); the bottom and top are flattened for the plate and the platen."""
    c = lab.specimen_centre(bed, shift)
    r = bed[:, 3]
    half = 0.5 * LAYER["width"]
    keep = ((np.abs(bed[:, 0] - c[0]) <= half - r) & (np.abs(bed[:, 1] - c[1]) <= half - r)
            & (np.abs(bed[:, 2] - c[2]) <= 0.5 * height))
    spec = lab.flatten_ends(bed[keep], c[2] - 0.5 * height, c[2] + 0.5 * height)
    return spec, c


def make_deck(grain, mats, spec_file, spec, c, sigma_n, interface_friction, plate_speed, plate="steel"):
    half = 0.5 * LAYER["width"]
    zlo, zhi = lab.z_extent(spec)
    materials = dict(mats)
    materials["interface"] = dict(lab.STEEL, friction=float(interface_friction))
    materials["platen"] = PLATEN
    # The platen grips like the layer itself: its grains stick to it with their own
    # surface energy, so the slip cannot choose the top instead of the plate.
    gamma = float(mats[grain].get("surface_energy", 0.0))
    pairs = [{"materials": [grain, "platen"], "friction": 1.0, "surface_energy": gamma}]
    if plate == "soil":
        # Spheres roll on a flat wall whatever its friction: with rolling resistance the two
        # walls hold their grains as a rough shear box's studs would.
        pairs[0]["rolling_friction"] = SOIL_WALL_ROLLING
    area = LAYER["width"] ** 2
    return {
        "name": "lab_shear",
        "domain": {"lo": [float(c[0] - half), float(c[1] - half), zlo - 0.002],
                   "hi": [float(c[0] + half), float(c[1] + half), zhi + 0.004],
                   "periodic": [True, True, False]},
        "gravity": [0, 0, 0],
        "time": {"steps": 1, "local_damping": 0.7},
        "materials": materials,
        "contact": {"pairs": pairs},
        "particles": {"source": "file", "file": os.path.abspath(spec_file), "material": grain},
        "walls": [
            {"type": "plane", "name": "plate", "point": [0.0, 0.0, zlo], "normal": [0, 0, 1],
             "material": "interface" if plate == "steel" else "platen",
             "velocity": [float(plate_speed), 0.0, 0.0]},
            {"type": "plane", "name": "platen", "point": [0.0, 0.0, zhi], "normal": [0, 0, -1],
             "material": "platen",
             "servo": {"stress": float(sigma_n), "area": area, "max_speed": SERVO_MAX_SPEED}},
        ],
        "output": {"series_interval": 1, "checkpoint_interval": 0, "checkpoint_keep": 2, "progress_seconds": 0},
        "guards": {"max_speed": 500.0, "max_overlap": 0.3},
    }


def platen_settled(s, sigma_n, since_step):
    rows = s["step"] > since_step
    if rows.sum() < 4:
        return False
    last = np.flatnonzero(rows)[-max(1, rows.sum() // 4):]
    stress = s["platen_fz"][last] / s["platen_area"][last]
    return bool(np.all(np.abs(stress / sigma_n - 1.0) <= TOL))


def grip(out, zlo, plate_speed):
    """The lowest grains' (centre within a diameter of the plate) mean x velocity over the
    plate's, from the last checkpoint."""
    files = sorted(glob.glob(os.path.join(out, "checkpoint", "ckpt_*.h5")))
    with h5py.File(files[-1], "r") as f:
        x, v, r = f["/particles/x"][:], f["/particles/v"][:], f["/particles/radius"][:]
    low = x[:, 2] - r <= zlo + 2.0 * lab.PARTICLE_RADIUS_MAX
    return float(np.mean(v[low, 0]) / plate_speed)


def run_stress(args, grain, mats, spec, c, sigma_n, work):
    """One interface shear run at sigma_n into `work`, analysed."""
    os.makedirs(work, exist_ok=True)
    spec_file = os.path.join(work, "specimen.csv")
    lab.save_specimen(spec, spec_file)
    zlo, _ = lab.z_extent(spec)
    deck = make_deck(grain, mats, spec_file, spec, c, sigma_n, args.interface_friction, 0.0, args.plate)
    dt = lab.probe_dt(args.kerf, deck, work)
    shear_steps = int(math.ceil(args.slip / args.speed / dt))
    deck["output"]["series_interval"] = max(1, (2 * CONSOL_STEPS + shear_steps) // lab.SERIES_ROWS)
    path = os.path.join(work, "deck.yaml")
    out = os.path.join(work, "run")
    t0 = time.time()
    consol, settled = 0, False
    while not settled and consol < CONSOL_MAX_STEPS:
        consol += CONSOL_STEPS
        deck["time"]["steps"] = consol
        lab.write_yaml(deck, path)
        lab.run_kerf(args.kerf, path, out, restart=consol > CONSOL_STEPS)
        settled = platen_settled(lab.read_series(out), sigma_n, consol - CONSOL_STEPS)
    if not settled:
        print(f"warning: sigma_n {sigma_n:g} Pa: the platen did not settle within {TOL * 100:g}% in "
              f"{consol} steps; shearing anyway")
    deck["walls"][0]["velocity"] = [float(args.speed), 0.0, 0.0]
    deck["time"]["steps"] = consol + shear_steps
    lab.write_yaml(deck, path)
    lab.run_kerf(args.kerf, path, out, restart=True)
    s = lab.read_series(out)
    area = s["platen_area"]
    rows = s["step"] > consol
    slip = (s["step"][rows] - consol) * dt * args.speed
    tau = -s["plate_fx"][rows] / area[rows]
    sig = -s["plate_fz"][rows] / area[rows]
    sliding = slip >= (1.0 - SLIDING) * args.slip
    g = grip(out, zlo, args.speed)
    return {"sigma_n_target": float(sigma_n), "sigma_n": float(np.mean(sig[sliding])),
            "tau_peak": float(tau.max()), "slip_at_peak": float(slip[int(np.argmax(tau))]),
            "tau_sliding": float(np.mean(tau[sliding])), "tau_sliding_sd": float(np.std(tau[sliding])),
            "grip": g, "slides_at_plate": bool(g < GRIP_SLIDES),
            "platen_rise": float(s["platen_dz"][-1] - s["platen_dz"][np.flatnonzero(rows)[0]]),
            "consolidation_steps": consol, "consolidated": settled, "steps": consol + shear_steps, "dt": dt,
            "particles": int(len(spec)), "wall_seconds": time.time() - t0,
            "curve": {"slip": slip, "tau": tau, "sigma_n": sig}}


def adhesion_excess(runs, reference):
    """Per normal stress, the excess of a run's sliding shear stress over the cohesionless
    interface's: `reference` holds the runs of the same grains without a wall surface
    energy, whose tau / sigma_n is taken at each run's own sigma_n (the servo holds each
    within a few per cent of its target, not at the same value). Miedema's adhesion a,
    stress by stress."""
    return [r["tau_sliding"] - r0["tau_sliding"] / r0["sigma_n"] * r["sigma_n"] for r, r0 in zip(runs, reference)]


def fit_envelope(sigma, tau):
    """Least-squares tau = a + sigma tan(delta): adhesion [Pa], delta [deg]."""
    slope, a = np.polyfit(np.asarray(sigma, float), np.asarray(tau, float), 1)
    return {"adhesion": float(a), "friction_angle": math.degrees(math.atan(slope)), "tan_delta": float(slope)}


def envelope_text(fit, plate):
    """The fitted line in words: an interface's adhesion and friction angle on steel, or the
    soil's own cohesion and friction angle on horizontal planes."""
    what = ("interface: adhesion", "friction angle") if plate == "steel" else \
        ("soil (horizontal planes): cohesion", "friction angle")
    return f"{what[0]} {fit['adhesion'] / 1e3:.4g} kPa, {what[1]} {fit['friction_angle']:.3g} deg"


def plot(path, runs, fit, plate="steel"):
    fig, axs = lab.figure(2, (10, 4))
    for r in runs:
        c = r["curve"]
        axs[0].plot(c["slip"] * 1e3, c["tau"] / 1e3, label=f"sigma_n {r['sigma_n_target'] / 1e3:g} kPa")
    axs[0].set_xlabel("plate slip [mm]")
    axs[0].set_ylabel("shear stress on the plate [kPa]")
    s = np.array([r["sigma_n"] for r in runs])
    t = np.array([r["tau_sliding"] for r in runs])
    axs[1].plot(s / 1e3, t / 1e3, "ko", label="sliding")
    title = "sliding shear stress"
    if fit is not None:
        x = np.linspace(0.0, 1.1 * s.max(), 20)
        axs[1].plot(x / 1e3, (fit["adhesion"] + fit["tan_delta"] * x) / 1e3, "r-", label="fit")
        title = envelope_text(fit, plate)
    axs[1].set_xlabel("normal stress [kPa]")
    axs[1].set_ylabel("shear stress [kPa]")
    axs[1].set_title(title)
    lab.save_figure(fig, axs, path)


def shear_test(args, grain, mats, bonds, bed):
    if lab.bonded(bonds):
        raise SystemExit(f"{args.material}: the interface shear test is for granular materials (no bonds)")
    spec, c = cut_layer(bed, args.shift, args.layer_height)
    runs = [run_stress(args, grain, mats, spec, c, s, os.path.join(args.out, f"n{k}_{s:g}"))
            for k, s in enumerate(args.normal)]
    cols = [np.column_stack([np.full(len(r["curve"]["tau"]), r["sigma_n_target"]), r["curve"]["slip"],
                             r["curve"]["tau"], r["curve"]["sigma_n"]]) for r in runs]
    np.savetxt(os.path.join(args.out, "curve.csv"), np.vstack(cols), delimiter=",", comments="",
               header="normal_stress_target,slip,tau,sigma_n")
    fit = fit_envelope([r["sigma_n"] for r in runs], [r["tau_sliding"] for r in runs]) if len(runs) >= 2 else None
    plot(os.path.join(args.out, "curve.png"), runs, fit, args.plate)
    for r in runs:
        del r["curve"]
    res = {"test": "shear", "runs": runs, "particles": runs[0]["particles"], "speed": args.speed,
           "slip": args.slip, "plate": args.plate, "layer_height": args.layer_height,
           "interface_friction": args.interface_friction,
           "wall_surface_energy": float(mats[grain].get("wall_surface_energy", 0.0)),
           "wall_seconds": sum(r["wall_seconds"] for r in runs)}
    if fit is not None:
        res["fit"] = fit
    return res


def report(res):
    for r in res["runs"]:
        where = "slides at the plate" if r["slides_at_plate"] else "slip in the layer"
        print(f"sigma_n {r['sigma_n_target'] / 1e3:g} kPa (held {r['sigma_n'] / 1e3:.4g}): tau peak "
              f"{r['tau_peak'] / 1e3:.4g} kPa at {r['slip_at_peak'] * 1e3:.3g} mm, sliding "
              f"{r['tau_sliding'] / 1e3:.4g} kPa (sd {r['tau_sliding_sd'] / 1e3:.2g}); grip {r['grip']:.2f} "
              f"({where}); {r['wall_seconds']:.0f} s")
    if "fit" in res:
        plate = res.get("plate", "steel")
        f = res["fit"]
        plate_mu = f"; the plate's friction coefficient {res['interface_friction']:g}" if plate == "steel" else ""
        print(f"{envelope_text(f, plate)} (tan {f['tan_delta']:.3g}{plate_mu})")
    else:
        print("one normal stress: give two or more (--normal a,b) for adhesion and friction angle")
