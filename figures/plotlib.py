"""Shared plotting helpers for figures/figNN_*.py (matplotlib, no display)."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

plt.rcParams.update({"font.size": 9, "axes.labelsize": 10, "legend.fontsize": 8,
                     "figure.dpi": 150, "savefig.bbox": "tight"})


def start(snakemake):
    """Send stderr (warnings, tracebacks) to the rule's log."""
    sys.stderr = open(snakemake.log[0], "w")


def size_label(d_um):
    return f"{d_um:g} µm"


def size_colours(sizes):
    """One colour per size, coarse (dark) to fine (light), stable across figures."""
    sizes = sorted(sizes, reverse=True)
    cmap = plt.get_cmap("viridis")
    n = max(len(sizes) - 1, 1)
    return {d: cmap(0.85 * i / n) for i, d in enumerate(sizes)}


def errorbar_std(std):
    """Seed std as an error bar: none (0) where a single seed gives no spread."""
    return np.nan_to_num(np.asarray(std, dtype=float), nan=0.0)


def save(fig, outputs):
    """Save one figure to every output path (PNG and PDF). The tight bounding box of a 3-D
    panel leaves out its z label (matplotlib 3.6): named, so that it is not cropped."""
    labels = [ax.zaxis.label for ax in fig.axes if hasattr(ax, "zaxis")]
    for path in outputs:
        fig.savefig(path, bbox_extra_artists=labels or None)
    plt.close(fig)


def no_data(ax, what, text="no data"):
    """A plain panel saying there is nothing to draw (and a line in the rule's log, so that an
    empty sample is seen without opening the figure). `what` names the panel, e.g. a size."""
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4")
    print(f"{what}: no data ({text})", file=sys.stderr)


def fit_failure(status):
    """Why a fit was not made, short enough for a legend: fitlib's status without the
    'not fitted: ' prefix and the parenthesised detail."""
    return str(status).removeprefix("not fitted: ").split(" (")[0]


def errorbar_or_plot(ax, x, y, xerr=None, yerr=None, **style):
    """Points with seed-std error bars; plain markers where no bar has a length (one seed),
    so that the legend does not show error-bar caps that the plot lacks."""
    bars = [np.asarray(e, dtype=float) for e in (xerr, yerr) if e is not None]
    if any(np.any(b > 0) for b in bars):
        return ax.errorbar(x, y, xerr=xerr, yerr=yerr, **style)
    style = {k: v for k, v in style.items() if k not in ("capsize", "elinewidth", "ecolor")}
    return ax.plot(x, y, style.pop("fmt", "o"), **style)
