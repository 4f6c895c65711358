"""Fig. 12: porosity against the force ratio (Eq. 11 left, Eq. 12 right), with our Eq. 13 fit
for each sign of beta where one was made (the legend says why not otherwise) and the paper's
parameters."""
import numpy as np
import pandas as pd

from plotlib import errorbar_or_plot, errorbar_std, fit_failure, no_data, plt, save, start

import fitlib

start(snakemake)
by_size = pd.read_csv(snakemake.input.by_size)
fits = pd.read_csv(snakemake.input.fits)
paper = pd.read_csv(snakemake.input.paper)
stat = snakemake.params.statistic

fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
for ax, q, label in zip(axes, ("chi_v", "chi_v_prime"), (r"$\chi_v$ (Eq. 11)", r"$\chi'_v$ (Eq. 12)")):
    col = f"{q}_{stat}"
    x = by_size[f"{col}_mean"] if f"{col}_mean" in by_size else pd.Series(dtype=float)
    finite = x[np.isfinite(x) & (x > 0)]
    if len(finite):
        errorbar_or_plot(ax, x, by_size["porosity_mean"], xerr=errorbar_std(by_size[f"{col}_std"]),
                         yerr=errorbar_std(by_size["porosity_std"]), fmt="o", ms=4, capsize=2,
                         color="C0", label="this work")
        lo, hi = finite.min() / 10, finite.max() * 10
    else:
        no_data(ax, q, f"no {label.split()[0]} in any sample")
        lo, hi = 1e-2, 1e6  # the paper's range, for its curves
    chi = np.logspace(np.log10(lo), np.log10(hi), 300)
    unfitted = {}  # reason -> signs of beta, one legend line each
    for _, fit in fits[fits["quantity"] == q].iterrows():
        sign = "<" if fit["beta_sign"] == "negative" else ">"
        if fit["status"] == "fitted":
            ax.plot(chi, fitlib.eq13(chi, fit["eps0"], fit["alpha"], fit["beta"]),
                    "-" if sign == "<" else ":", color="C1", lw=1,
                    label=f"our Eq. 13 fit, β {sign} 0")
        else:
            unfitted.setdefault(fit_failure(fit["status"]), []).append(f"β {sign} 0")
    for reason, signs in unfitted.items():
        ax.plot([], [], " ", label=f"no Eq. 13 fit with {' or '.join(signs)}:\n{reason}")
    for _, ref in paper[paper["quantity"] == q].iterrows():
        ax.plot(chi, fitlib.eq13(chi, ref["eps0"], ref["alpha"], ref["beta"]),
                "--" if ref["note"].startswith("as printed") else "-.", color="0.4", lw=1,
                label=f"paper, β = {ref['beta']:g}" + ("" if ref["note"].startswith("as printed") else " (sign repaired)"))
    ax.set_xscale("log")
    ax.set_xlabel(f"force ratio {label}, {stat} over the sample")
    ax.legend(fontsize=7)
axes[0].set_ylabel("porosity ε")
fig.tight_layout()
save(fig, snakemake.output)
