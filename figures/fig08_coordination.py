"""Fig. 8: coordination number distribution at the contact separation, per size (seed mean,
error bars ± 1 seed std, drawn above the markers)."""
import numpy as np
import pandas as pd
from matplotlib.container import ErrorbarContainer

from plotlib import (errorbar_or_plot, errorbar_std, no_data, plt, save, seed_spread_note,
                     size_colours, size_label, start)


def figure(cn, c):
    """cn: coordination_by_size (d_um, c, coordination, n_seeds, fraction_mean, fraction_std)."""
    cn = cn[np.isclose(cn["c"], c)]
    sizes = sorted(cn["d_um"].unique(), reverse=True)
    colours = size_colours(sizes)
    fig, ax = plt.subplots(figsize=(4.5, 3.2))
    for d in sizes:
        part = cn[cn["d_um"] == d].sort_values("coordination")
        bars = errorbar_or_plot(ax, part["coordination"], part["fraction_mean"],
                                yerr=errorbar_std(part["fraction_std"]), fmt="o-", ms=2.5, lw=1,
                                capsize=2, color=colours[d], label=size_label(d))
        if isinstance(bars, ErrorbarContainer):  # the bars above the markers
            for bar in bars.lines[2]:
                bar.set_zorder(3)
    if not sizes:
        no_data(ax, f"c = {c:g}")
    ax.set_xlabel(f"coordination number (c = {c:g})")
    ax.set_ylabel("frequency")
    if sizes:
        ax.legend(title=seed_spread_note(cn["n_seeds"]), title_fontsize=7, loc="upper left",
                  bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)  # beside: clear of the bars
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.coordination), smk.params.settings["contact_separation"]),
         smk.output)

