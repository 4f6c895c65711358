"""Fig. 9: mean coordination against porosity for several critical separations, with our
Eq. 10 fit where one was made (solid; the legend says why not otherwise) and the paper's
Eq. 10 at c = 1.005 (dashed)."""
import numpy as np
import pandas as pd
from matplotlib.legend_handler import HandlerTuple

from plotlib import errorbar_or_plot, errorbar_std, fit_failure, plt, save, start

import fitlib  # workflow/scripts/fitlib.py (on PYTHONPATH: workflow/rules/common.smk)

start(snakemake)
by_size = pd.read_csv(snakemake.input.by_size)
fits = pd.read_csv(snakemake.input.fits)
paper = pd.read_csv(snakemake.input.paper)

fig, ax = plt.subplots(figsize=(4.5, 3.4))
eps = np.linspace(0.3, 1.0, 200)
unfitted = {}  # reason -> critical separations, one legend line each
handles, labels = [], []  # one legend entry per c: our points and our fit together
for k, (_, fit) in enumerate(fits.iterrows()):
    c = fit["c"]
    col = fitlib.coordination_column([x[:-5] for x in by_size.columns if x.endswith("_mean")], c)
    if col is None:
        continue
    colour = f"C{k}"
    points = errorbar_or_plot(ax, by_size["porosity_mean"], by_size[f"{col}_mean"],
                              xerr=errorbar_std(by_size["porosity_std"]),
                              yerr=errorbar_std(by_size[f"{col}_std"]),
                              fmt="o", ms=4, capsize=2, color=colour)
    handle = [points[0] if isinstance(points, list) else points]
    if fit["status"] == "fitted":
        handle += ax.plot(eps, fitlib.eq10(eps, fit["N0"], fit["m"], fit["n"]), "-",
                          color=colour, lw=1)
    else:
        unfitted.setdefault(fit_failure(fit["status"]), []).append(f"{c:g}")
    handles.append(tuple(handle))
    labels.append(f"c = {c:g}")
for reason, cs in unfitted.items():
    handles += ax.plot([], [], " ")
    labels.append(f"no Eq. 10 fit at c = {', '.join(cs)}:\n{reason}")
for _, ref in paper.iterrows():
    handles += ax.plot(eps, fitlib.eq10(eps, ref["N0"], ref["m"], ref["n"]), "--", color="0.4", lw=1)
    labels.append(f"paper's Eq. 10, c = {ref['c']:g}")
ax.set_xlabel("porosity ε")
ax.set_ylabel("mean coordination number N̄")
ax.legend(handles, labels, handler_map={tuple: HandlerTuple(ndivide=None)}, fontsize=7,
          title="ours: points" + (" and Eq. 10 fit" if fits["status"].eq("fitted").any() else ""),
          title_fontsize=7)
save(fig, snakemake.output)
