"""Fig. 9: mean coordination against porosity for several critical separations, with our
Eq. 10 fit where one was made (solid; the legend says why not otherwise) and the paper's
Eq. 10 at c = 1.005 (dashed)."""
import numpy as np
import pandas as pd

from plotlib import errorbar_or_plot, errorbar_std, fit_failure, plt, save, start

import fitlib  # workflow/scripts/fitlib.py (plotlib puts it on sys.path)

start(snakemake)
by_size = pd.read_csv(snakemake.input.by_size)
fits = pd.read_csv(snakemake.input.fits)
paper = pd.read_csv(snakemake.input.paper)

fig, ax = plt.subplots(figsize=(4.5, 3.4))
eps = np.linspace(0.3, 1.0, 200)
unfitted = {}  # reason -> critical separations, one legend line each
for k, (_, fit) in enumerate(fits.iterrows()):
    c = fit["c"]
    col = fitlib.coordination_column([x[:-5] for x in by_size.columns if x.endswith("_mean")], c)
    if col is None:
        continue
    colour = f"C{k}"
    errorbar_or_plot(ax, by_size["porosity_mean"], by_size[f"{col}_mean"],
                     xerr=errorbar_std(by_size["porosity_std"]),
                     yerr=errorbar_std(by_size[f"{col}_std"]),
                     fmt="o", ms=4, capsize=2, color=colour, label=f"ours, c = {c:g}")
    if fit["status"] == "fitted":
        ax.plot(eps, fitlib.eq10(eps, fit["N0"], fit["m"], fit["n"]), "-", color=colour, lw=1,
                label=f"our Eq. 10 fit, c = {c:g}")
    else:
        unfitted.setdefault(fit_failure(fit["status"]), []).append(f"{c:g}")
for reason, cs in unfitted.items():
    ax.plot([], [], " ", label=f"no Eq. 10 fit at c = {', '.join(cs)}:\n{reason}")
for _, ref in paper.iterrows():
    ax.plot(eps, fitlib.eq10(eps, ref["N0"], ref["m"], ref["n"]), "--", color="0.4", lw=1,
            label=f"paper's Eq. 10, c = {ref['c']:g}")
ax.set_xlabel("porosity ε")
ax.set_ylabel("mean coordination number N̄")
ax.legend(fontsize=7)
save(fig, snakemake.output)
