"""Fig. 4: porosity against particle size, ours (mean ± seed std) and the paper's Table II."""
import pandas as pd

from plotlib import errorbar_or_plot, errorbar_std, plt, save, start

start(snakemake)
ours = pd.read_csv(snakemake.input.by_size)
paper = pd.read_csv(snakemake.input.paper)

fig, ax = plt.subplots(figsize=(4, 3.2))
ax.plot(paper["d_um"], paper["porosity"], "s--", mfc="none", color="0.4", label="paper (Table II)")
errorbar_or_plot(ax, ours["d_um"], ours["porosity_mean"], yerr=errorbar_std(ours["porosity_std"]),
                 fmt="o-", capsize=3, color="C0", label="this work (mean ± seed std)"
                 if (ours["n_seeds"] > 1).any() else "this work (one seed)")
ax.set_xscale("log")
ax.set_xlabel("particle diameter d (µm)")
ax.set_ylabel("porosity ε")
ax.legend()
save(fig, snakemake.output)
