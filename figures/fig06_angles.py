"""Fig. 6: angular distribution P(θ) of the angles between contacts of the same particle, one
panel a size on shared axes (small multiples: the 60° and 120° peaks of each size read apart),
the coarsest size repeated in grey in every other panel for comparison."""
import numpy as np
import pandas as pd

from plotlib import (errorbar_std, grid_shape, no_data, plt, save, seed_spread_note,
                     size_label, start)


def figure(ang):
    """ang: angles_by_size (d_um, theta_deg, n_seeds, pdf_mean, pdf_std)."""
    sizes = sorted(ang["d_um"].unique(), reverse=True)
    nrow, ncol = grid_shape(len(sizes))
    fig, axes = plt.subplots(nrow, ncol, figsize=(2.6 * ncol + 0.4, 1.9 * nrow + 0.8),
                             squeeze=False, sharex=True, sharey=True)
    coarse = ang[ang["d_um"] == sizes[0]] if sizes else None
    for ax, d, letter in zip(axes.flat, sizes, "abcdefghijklmnopqrstuvwxyz"):
        part = ang[ang["d_um"] == d]
        if d != sizes[0]:
            ax.plot(coarse["theta_deg"], coarse["pdf_mean"], color="0.75", lw=0.8,
                    label=f"{size_label(sizes[0])} (coarsest)")
        ax.plot(part["theta_deg"], part["pdf_mean"], color="k", lw=1, label=size_label(d))
        band = errorbar_std(part["pdf_std"])  # seed std (none for one seed)
        ax.fill_between(part["theta_deg"], part["pdf_mean"] - band, part["pdf_mean"] + band,
                        color="C0", alpha=0.35, lw=0)
        ax.set_title(f"({letter}) {size_label(d)}", fontsize=8, loc="left")
    for ax in axes.flat:
        for t in (60, 120):
            ax.axvline(t, color="C3", lw=0.6, ls=":", zorder=0)
    for k in range(max(len(sizes), 1), nrow * ncol):
        axes.flat[k].set_visible(False)
    if not sizes:
        no_data(axes[0, 0], "P(θ)")
    # Equal touching spheres make no angle below 60°: the axis starts a little before the
    # first angle found, so the panels' width goes to the peaks.
    found = ang.loc[ang["pdf_mean"] > 0, "theta_deg"]
    lo = max(0.0, 10 * np.floor((found.min() - 5) / 10)) if len(found) else 0.0
    axes[0, 0].set_xlim(lo, 180)
    axes[0, 0].set_xticks([t for t in (0, 60, 120, 180) if t >= lo])
    for col in range(ncol):  # x labels under the lowest panel of each column
        lowest = max(r for r in range(nrow) if r * ncol + col < max(len(sizes), 1))
        axes[lowest, col].xaxis.set_tick_params(labelbottom=True)
        axes[lowest, col].set_xlabel("θ (degrees)")
    for ax in axes[:, 0]:
        ax.set_ylabel("P(θ) (per degree)")
    fig.suptitle("Dotted: 60° and 120°. Grey: the coarsest size. Blue band: "
                 + seed_spread_note(ang["n_seeds"] if len(ang) else [], "band").replace("band: ", ""),
                 fontsize=8)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.angles)), smk.output)

