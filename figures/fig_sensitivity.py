"""Which factors move N̄ and ε at which size: a dot chart of every factor's difference from
the baseline with ± 2 standard errors, one colour per size, and the paper's gap at each size
as a dashed line of that colour (a factor on its line would close the gap)."""
import numpy as np
import pandas as pd

from plotlib import no_data, plt, save, size_colours, size_label, start

start(snakemake)
tab = pd.read_csv(snakemake.input.csv)
sizes = sorted(tab["d_um"].unique())
colours = size_colours(sizes)
labels = sorted({(k, f, str(v)) for k, f, v in zip(tab["kind"], tab["factor"], tab["value"])},
                key=lambda t: (t[0] != "physics", t[1], t[2]))
ypos = {lab: i for i, lab in enumerate(labels)}
fig, axes = plt.subplots(1, 2, figsize=(10, 0.22 * len(labels) + 1.6), sharey=True)
quantities = [("coordination", "ΔN̄ (variant − baseline)"), ("porosity", "Δε (variant − baseline)")]
if tab.empty:
    for ax, (q, _) in zip(axes, quantities):
        no_data(ax, q)
for ax, (q, xlabel) in zip(axes, quantities):
    n = len(sizes)
    for k, d in enumerate(sizes):
        part = tab[np.isclose(tab["d_um"], d)]
        y = np.array([ypos[(a, b, str(c))] for a, b, c in
                      zip(part["kind"], part["factor"], part["value"])], float)
        y += (k - (n - 1) / 2) * 0.25
        se = np.nan_to_num(part[f"{q}_se"].to_numpy(float), nan=0.0)
        ax.errorbar(part[f"{q}_difference"], y, xerr=2 * se, fmt="o", ms=3.5, lw=0.8,
                    color=colours[d], label=size_label(d))
        gap = part[f"paper_{q}_gap"].dropna()
        if len(gap):
            ax.axvline(gap.iloc[0], color=colours[d], ls="--", lw=0.9)
    ax.axvline(0.0, color="0.5", lw=0.6)
    ax.set_xlabel(xlabel)
    ax.grid(axis="x", color="0.9")
axes[0].set_yticks(range(len(labels)))
axes[0].set_yticklabels([f"{f}: {v}" + (" (measured)" if k == "measurement" else "")
                         for k, f, v in labels])
axes[0].invert_yaxis()
if sizes:  # beside the panels: inside, it hides the rows at its corner
    axes[1].legend(title="size (dashed:\npaper − baseline)", loc="upper left",
                   bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
fig.suptitle("One factor at a time around the baseline: difference ± 2 standard errors")
save(fig, snakemake.output)
