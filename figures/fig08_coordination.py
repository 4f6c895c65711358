"""Fig. 8: coordination number distribution at the contact separation, per size."""
import numpy as np
import pandas as pd

from plotlib import errorbar_or_plot, errorbar_std, no_data, plt, save, size_colours, size_label, start

start(snakemake)
cn = pd.read_csv(snakemake.input.coordination)
c = snakemake.params.contact_separation
cn = cn[np.isclose(cn["c"], c)]
sizes = sorted(cn["d_um"].unique(), reverse=True)
colours = size_colours(sizes)

fig, ax = plt.subplots(figsize=(4.5, 3.2))
for d in sizes:
    part = cn[cn["d_um"] == d].sort_values("coordination")
    errorbar_or_plot(ax, part["coordination"], part["fraction_mean"],
                     yerr=errorbar_std(part["fraction_std"]), fmt="o-", ms=3, lw=1, capsize=2,
                     color=colours[d], label=size_label(d))
if not sizes:
    no_data(ax, f"c = {c:g}")
ax.set_xlabel(f"coordination number (c = {c:g})")
ax.set_ylabel("frequency")
if sizes:
    ax.legend()
save(fig, snakemake.output)
