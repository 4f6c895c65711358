"""Fig. 7: number of particle centres N(r) within r of a reference particle."""
import pandas as pd

from plotlib import errorbar_std, no_data, plt, save, size_colours, size_label, start

start(snakemake)
rdf = pd.read_csv(snakemake.input.rdf)
sizes = sorted(rdf["d_um"].unique(), reverse=True)
colours = size_colours(sizes)

fig, ax = plt.subplots(figsize=(4.5, 3.2))
for d in sizes:
    part = rdf[(rdf["d_um"] == d) & (rdf["r_d"] <= snakemake.params.r_max)]
    ax.plot(part["r_d"], part["n_within_mean"], color=colours[d], lw=1, label=size_label(d))
    band = errorbar_std(part["n_within_std"])  # seed std (none for one seed)
    ax.fill_between(part["r_d"], part["n_within_mean"] - band, part["n_within_mean"] + band, color=colours[d], alpha=0.25, lw=0)
ax.set_xlim(0.9, snakemake.params.r_max)
ax.set_xlabel("r / d")
ax.set_ylabel("N(r)")
if sizes:
    ax.legend()
else:
    no_data(ax, "N(r)")
save(fig, snakemake.output)
