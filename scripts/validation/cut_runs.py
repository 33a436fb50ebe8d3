"""Running a cutting case with kerf and reducing its series to the numbers the
validation compares: the shared part of the case sweeps and scripts/validation."""
import json
import math
import os
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts", "plot"))
from cut_series import rows as series_rows  # noqa: E402


def kerf_binary():
    """build/bin/kerf, or $KERF (ctest passes its target)."""
    return os.environ.get("KERF", os.path.join(ROOT, "build", "bin", "kerf"))


def run(deck, out, sets, ranks=2, quiet=True, command="run"):
    """kerf run DECK --out OUT --set k=v ... (or `kerf prepare`, OUT the bed file); raises
    with kerf's own message on failure."""
    mpirun = os.environ.get("MPIEXEC", "mpirun")
    cmd = [mpirun, "--oversubscribe", "-np", str(ranks), kerf_binary(), command, deck, "--out", out]
    for k, v in sets.items():
        cmd += ["--set", f"{k}={v}"]
    if quiet and command == "run":
        cmd.append("-q")
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stdout[-3000:]}{done.stderr[-3000:]}")
    if command == "run":
        with open(os.path.join(out, "command.txt"), "w") as f:
            f.write(" ".join(cmd) + "\n")


def prepare_once(deck, bed, sets, ranks=2):
    """`kerf prepare` into the bed file BED unless it exists."""
    if not os.path.exists(bed):
        run(deck, bed, sets, ranks, command="prepare")


def cut_once(deck, folder, sets, ranks=2):
    """Runs the cut into FOLDER unless a finished run is there (run() writes command.txt
    last), and returns its cut_summary with the run's particle count and wall time."""
    if not os.path.exists(os.path.join(folder, "command.txt")):
        run(deck, folder, sets, ranks)
    s = cut_summary(folder)
    with open(os.path.join(folder, "run.json")) as f:
        info = json.load(f)["run"]
    s.update(particles=info.get("particles", 0), wall_seconds=info["wall_seconds"])
    return s


def cut_summary(folder, tool="blade", start=0.5):
    """Means over the rows whose tool travel lies past `start` of the last row's travel:
    -F_x, -F_z, the water's part of -F_x, the lowest pore pressure and the largest
    cavitated volume over those rows, and fx_se, the standard error of the mean -F_x
    (block_error). Every value must be finite."""
    rows = series_rows(folder)
    dx = [abs(float(r[f"{tool}_dx"])) for r in rows]
    sel = [r for r, d in zip(rows, dx) if d > start * dx[-1]]
    if not sel:
        raise RuntimeError(f"{folder}: no rows past {start} of the travel")

    def mean(key, sign=-1.0):
        return sign * sum(float(r[key]) for r in sel) / len(sel)

    out = {"travel": dx[-1], "rows": len(sel), "fx": mean(f"{tool}_fx"), "fz": mean(f"{tool}_fz"),
           "fx_se": block_error([-float(r[f"{tool}_fx"]) for r in sel])}
    if f"{tool}_water_fx" in rows[0]:
        out["water_fx"] = mean(f"{tool}_water_fx")
        out["pore_p_min"] = min(float(r["pore_p_min"]) for r in sel)
        out["cavitated_volume"] = max(float(r["cavitated_volume"]) for r in sel)
    for k, v in out.items():
        if not math.isfinite(v) and k != "fx_se":  # too few rows for blocks: nan, not an error
            raise RuntimeError(f"{folder}: {k} is {v}")
    return out


def block_error(values, blocks=4):
    """The standard error of the mean of a correlated series: the spread of the means of
    `blocks` consecutive blocks over sqrt(blocks). The rows of a cut are correlated over a
    chip's length, so the rows' own spread over sqrt(rows) would understate it; a few
    blocks each longer than a chip do not (with a trend, the blocks also hold it)."""
    if len(values) < 2 * blocks:
        return float("nan")
    n = len(values)
    means = [sum(values[k * n // blocks:(k + 1) * n // blocks]) / ((k + 1) * n // blocks - k * n // blocks)
             for k in range(blocks)]
    m = sum(means) / blocks
    return math.sqrt(sum((x - m) ** 2 for x in means) / (blocks - 1) / blocks)


def save(path, data):
    with open(path, "w") as f:
        json.dump(data, f, indent=1, sort_keys=True)


def load(path):
    with open(path) as f:
        return json.load(f)
