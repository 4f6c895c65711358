"""Shared plotting helpers for figures/figNN_*.py (matplotlib, no display).

Each figure script of the paper's figures has a function that builds its matplotlib Figure from
data frames (what the tests call) and a main(snakemake) that reads the rule's inputs, builds and
saves it; the figure rule runs main through figures/draw.py."""
import math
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


def seed_spread_note(n_seeds, what="error bars"):
    """What an error bar (or band) is: the sample standard deviation over seeds (ddof = 1,
    aggregatelib.by_size), with how many seeds; none with one seed."""
    counts = sorted({int(n) for n in n_seeds if n == n})
    if not counts or counts[-1] < 2:
        return f"one seed: no {what}"
    seeds = f"{counts[0]}" if len(counts) == 1 else f"{counts[0]}–{counts[-1]}"
    return f"{what}: ± 1 std over {seeds} seeds"


def errorbar_std(std):
    """Seed std as an error bar: none (0) where a single seed gives no spread."""
    return np.nan_to_num(np.asarray(std, dtype=float), nan=0.0)


def save(fig, outputs):
    """Save one figure to every output path (PNG and PDF). The tight bounding box of a 3-D
    panel leaves out its z label (matplotlib 3.6): named, so that it is not cropped."""
    labels = [ax.zaxis.label for ax in fig.axes if hasattr(ax, "zaxis")]
    extra = fig.get_default_bbox_extra_artists() + labels if labels else None  # suptitle kept
    for path in outputs:
        fig.savefig(path, bbox_extra_artists=extra)
    plt.close(fig)


def no_data(ax, what, text="no data"):
    """A plain panel saying there is nothing to draw (and a line in the rule's log, so that an
    empty sample is seen without opening the figure). `what` names the panel, e.g. a size."""
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4")
    print(f"{what}: no data ({text})", file=sys.stderr)


def corner_note(ax, text, loc="lower right", y=None):
    """A short note inside a panel's corner (e.g. why a fit is missing): words without a line
    sample do not belong in a legend. y (axes fraction) lifts it off a curve along the edge."""
    x = 0.98 if "right" in loc else 0.02
    y = y if y is not None else (0.03 if "lower" in loc else 0.97)
    return ax.text(x, y, text, transform=ax.transAxes, fontsize=7, color="0.3",
                   ha="right" if "right" in loc else "left",
                   va="bottom" if "lower" in loc else "top")


def grid_shape(n, max_columns=3):
    """(rows, columns) of a small-multiple grid for n panels: 2 columns up to 4, else 3."""
    ncol = min(2 if n <= 4 else max_columns, max(n, 1))
    return max(math.ceil(n / ncol), 1), ncol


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
