"""Helpers the cases' plot scripts share: a run's series.csv rows, a running mean over a
window of tool travel, and writing the figure."""
import csv
import os


def rows(folder):
    """The rows of FOLDER/series.csv as dicts of strings."""
    with open(os.path.join(folder, "series.csv")) as f:
        return list(csv.DictReader(f))


def smooth(xs, ys, width):
    """Mean of ys over the points whose x lies within width/2 of each x."""
    out = []
    for x in xs:
        sel = [y for xx, y in zip(xs, ys) if abs(xx - x) <= width / 2]
        out.append(sum(sel) / len(sel))
    return out


def save(fig, png, dpi=120):
    """Lays the figure out, writes it to png and says so."""
    fig.tight_layout()
    fig.savefig(png, dpi=dpi)
    print(f"wrote {png}")


def dress(ax, xlabel, ylabel, legend=8):
    """Labels an axis, adds its legend (font size `legend`; None: no legend) and a light
    grid."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend(fontsize=legend)
    ax.grid(alpha=0.3)


def solid_layers(bed_h5, dz):
    """Solid volume of the grains whose centres fall in each horizontal layer dz thick,
    from the floor up, in a settled bed file: (layer lower edges, volumes, highest centre)."""
    import h5py
    import numpy as np
    with h5py.File(bed_h5, "r") as f:
        x, r = f["/particles/x"][:], f["/particles/radius"][:]
    edges = np.arange(0.0, x[:, 2].max() + dz, dz)
    layer = np.histogram(x[:, 2], bins=edges, weights=4.0 / 3.0 * np.pi * r**3)[0]
    return edges[:-1], layer, float(x[:, 2].max())


def breaks_below(folder, cut_line, x_lo, x_hi):
    """Depths below the cutting line of the bonds broken (cracks.csv) whose bond centre
    lies below it, with x in (x_lo, x_hi]: the crushed zone of a rock cut
    (cases/rock_linear_cut/README.md "Crushed zone"), as an array (empty without cracks)."""
    import numpy as np
    path = os.path.join(folder, "cracks.csv")
    if not os.path.exists(path):
        return np.zeros(0)
    with open(path) as f:
        depth = [cut_line - float(r["z"]) for r in csv.DictReader(f) if x_lo < float(r["x"]) <= x_hi]
    depth = np.array(depth)
    return depth[depth > 0]
