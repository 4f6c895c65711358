"""Shared plotting helpers for figures/figNN_*.py (matplotlib, no display)."""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The fits' model functions live in workflow/scripts/fitlib.py: one definition for fit and plot.
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))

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
    """Save one figure to every output path (PNG and PDF)."""
    for path in outputs:
        fig.savefig(path)
    plt.close(fig)


def no_data(ax, text="no data for this panel"):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, color="0.4")
