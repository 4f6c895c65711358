"""Fig. 4: porosity against particle size, ours (seed mean, ± 1 seed std) and the paper's
Table II; below, our difference from the paper at its sizes, on a scale where the seed spread
shows (on the upper panel the bars are smaller than the markers)."""
import numpy as np
import pandas as pd

from plotlib import errorbar_or_plot, errorbar_std, no_data, plt, save, seed_spread_note, start


def figure(ours, paper):
    """ours: summary_by_size (d_um, n_seeds, porosity_mean, porosity_std); paper: Table II."""
    fig, (ax, dax) = plt.subplots(2, 1, figsize=(4, 4.6), sharex=True,
                                  gridspec_kw={"height_ratios": [2.2, 1]})
    ax.plot(paper["d_um"], paper["porosity"], "s--", mfc="none", color="0.4", label="paper (Table II)")
    bars = errorbar_std(ours["porosity_std"])
    errorbar_or_plot(ax, ours["d_um"], ours["porosity_mean"], yerr=bars, fmt="o-", ms=4,
                     capsize=3, color="C0", label="this work (seed mean)")
    ax.set_xscale("log")
    ax.set_ylabel("porosity ε")
    ax.legend(title=seed_spread_note(ours["n_seeds"]), title_fontsize=7)
    both = ours.merge(paper[["d_um", "porosity"]], on="d_um", suffixes=("", "_paper"))
    both = both.assign(bar=errorbar_std(both["porosity_std"]))
    dax.axhline(0, color="0.4", lw=0.8, ls="--")
    if len(both):
        errorbar_or_plot(dax, both["d_um"], both["porosity_mean"] - both["porosity"],
                         yerr=both["bar"], fmt="o", ms=4, capsize=3, color="C0")
        span = max(float(np.nanmax(np.abs(both["porosity_mean"] - both["porosity"]) + both["bar"])), 1e-3)
        dax.set_ylim(-1.25 * span, 1.25 * span)
    else:
        no_data(dax, "ε − ε (paper)", "no size of Table II")
    dax.set_ylabel("ε − ε (paper)")
    dax.set_xlabel("particle diameter d (µm)")
    fig.align_ylabels()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.by_size), pd.read_csv(smk.input.paper)), smk.output)

