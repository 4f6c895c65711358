"""Fig. 12: porosity against the force ratio (Eq. 11 left, Eq. 12 right), with our Eq. 13
fits for both signs of beta and the paper's parameters."""
import numpy as np
import pandas as pd

from plotlib import errorbar_std, plt, save, start

import fitlib

start(snakemake)
by_size = pd.read_csv(snakemake.input.by_size)
fits = pd.read_csv(snakemake.input.fits)
paper = pd.read_csv(snakemake.input.paper)
stat = snakemake.params.statistic

fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
for ax, q, label in zip(axes, ("chi_v", "chi_v_prime"), ("χ_v (Eq. 11)", "χ′_v (Eq. 12)")):
    col = f"{q}_{stat}"
    if f"{col}_mean" in by_size:
        x, y = by_size[f"{col}_mean"], by_size["porosity_mean"]
        ax.errorbar(x, y, xerr=errorbar_std(by_size[f"{col}_std"]), yerr=errorbar_std(by_size["porosity_std"]),
                    fmt="o", ms=4, capsize=2, color="C0", label="this work")
        finite = x[np.isfinite(x) & (x > 0)]
        lo, hi = (finite.min() / 10, finite.max() * 10) if len(finite) else (1e-2, 1e6)
    else:
        lo, hi = 1e-2, 1e6
    chi = np.logspace(np.log10(lo), np.log10(hi), 300)
    for _, fit in fits[fits["quantity"] == q].iterrows():
        if fit["status"] == "fitted":
            ax.plot(chi, fitlib.eq13(chi, fit["eps0"], fit["alpha"], fit["beta"]),
                    "-" if fit["beta_sign"] == "negative" else ":", color="C1", lw=1,
                    label=f"Eq. 13 fit, β {'<' if fit['beta_sign'] == 'negative' else '>'} 0")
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
