"""The size-distribution study's figure: porosity (left) and mean coordination number N̄ (right)
against the lognormal's geometric standard deviation σ_g (1: monosized), one series a median
size, seed means ± 1 seed std. On the right, N̄ of the smallest and the largest size class
where the table has them (dashed, lighter), so that the small particles' fewer contacts show
beside the overall mean.

Input: the study's aggregate table, one row a median size and point of the sweep
(aggregatelib.by_size with grid.sweep: one column per swept scene key, named by its dotted key).
The column names are the constants below."""
import re

import numpy as np
import pandas as pd

from plotlib import (errorbar_or_plot, errorbar_std, no_data, plt, save, seed_spread_note,
                     size_colours, size_label, start)

SIZE = "d_um"                                      # the lognormal's median diameter
SEEDS = "n_seeds"
DISTRIBUTION = "particles.size_distribution"       # monosized rows sit at σ_g = 1
GEOMETRIC_STD = "particles.lognormal.geometric_std"
POROSITY = "porosity"                              # <name>_mean, <name>_std
COORDINATION = "coordination_mean"
# N̄ of one size class, e.g. coordination_mean_class_small_mean: its label is the class's name
CLASS_COORDINATION = re.compile(r"^coordination_mean_class_(?P<label>.+)_mean$")
CLASS_MARKERS = "v^sD<>"


def widths(table):
    """σ_g of each row: the swept geometric std, 1 where the packing is monosized (whatever
    geometric std its scene carries unused) or where the table has no such column."""
    if GEOMETRIC_STD not in table:
        return pd.Series(1.0, index=table.index)
    sigma = pd.to_numeric(table[GEOMETRIC_STD], errors="coerce").fillna(1.0)
    if DISTRIBUTION in table:
        sigma = sigma.where(table[DISTRIBUTION].astype(str) != "monosized", 1.0)
    return sigma


def classes(table):
    """[(class label, mean column)] of the smallest and the largest size class whose N̄ the
    table holds (the first and the last in column order, the aggregate's class 0 up): the
    classes between would crowd the panel, and their N̄ lies between (the report's table
    lists them all)."""
    found = [(m["label"], col) for col in table.columns if (m := CLASS_COORDINATION.match(col))]
    return found if len(found) <= 2 else [found[0], found[-1]]


def figure(table):
    """table: the aggregate (SIZE, SEEDS, the distribution keys, <POROSITY>_mean/_std,
    <COORDINATION>_mean/_std, per-class N̄ columns where measured)."""
    table = table.assign(_sigma=widths(table))
    sizes = sorted(table[SIZE].unique(), reverse=True)
    colours = size_colours(sizes)
    per_class = classes(table)
    fig, (eax, nax) = plt.subplots(1, 2, figsize=(9.6, 3.6), sharex=True)
    for d in sizes:
        part = table[table[SIZE] == d].sort_values("_sigma")
        for ax, q in ((eax, POROSITY), (nax, COORDINATION)):
            errorbar_or_plot(ax, part["_sigma"], part[f"{q}_mean"],
                             yerr=errorbar_std(part.get(f"{q}_std", np.nan)), fmt="o-", ms=4,
                             lw=1, capsize=2, color=colours[d], label=f"{size_label(d)} median")
        for k, (label, col) in enumerate(per_class):
            std = col[:-len("_mean")] + "_std"
            have = part[np.isfinite(part[col])]
            if len(have):
                errorbar_or_plot(nax, have["_sigma"], have[col],
                                 yerr=errorbar_std(have[std]) if std in have else None,
                                 fmt=f"{CLASS_MARKERS[k % len(CLASS_MARKERS)]}--", ms=3, lw=0.8,
                                 capsize=2, color=colours[d], alpha=0.6,
                                 label=f"{size_label(d)}, class {label}")
    if not sizes:
        no_data(eax, "porosity")
        no_data(nax, "N̄")
    eax.set_ylabel("porosity ε")
    nax.set_ylabel("mean coordination number N̄")
    for ax in (eax, nax):
        ax.set_xlabel("σ_g, geometric std of d (1: monosized)")
    if sizes:
        nax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                   title=seed_spread_note(table[SEEDS]) + ("\ndashed: N̄ of a size class"
                                                           if per_class else ""), title_fontsize=7)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.table)), smk.output)
