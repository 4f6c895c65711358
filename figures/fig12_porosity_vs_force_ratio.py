"""Fig. 12: porosity against the force ratio (Eq. 11 left, Eq. 12 right), seed means ± 1 seed
std, with our Eq. 13 fit for each sign of β where one was made (over the force ratios of our
runs; a note says why not otherwise) and the paper's parameters."""
import numpy as np
import pandas as pd

from force_ratio_axes import RATIOS, chi_range, draw_paper_eq13, label_axes
from plotlib import (corner_note, errorbar_or_plot, errorbar_std, fit_failure, no_data, plt, save,
                     seed_spread_note, start)

import fitlib


def figure(by_size, fits, paper, statistic):
    """by_size: summary_by_size; fits: our eq13.csv; paper: paper/reference/eq13.csv;
    statistic: mean or geomean (which per-packing ratio is on the axis)."""
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), sharey=True)
    for ax, (q, label) in zip(axes, RATIOS):
        col = f"{q}_{statistic}"
        x = by_size[f"{col}_mean"] if f"{col}_mean" in by_size else pd.Series(dtype=float)
        finite = x[np.isfinite(x) & (x > 0)]
        if len(finite):
            errorbar_or_plot(ax, x, by_size["porosity_mean"], xerr=errorbar_std(by_size[f"{col}_std"]),
                             yerr=errorbar_std(by_size["porosity_std"]), fmt="o", ms=4, capsize=2,
                             color="C0", label="this work")
        else:
            no_data(ax, q, f"no {label.split()[0]} in any sample")
        chi = np.logspace(np.log10(finite.min()), np.log10(finite.max()), 300) if len(finite) else []
        unfitted = {}  # reason -> signs of beta, one note line each
        for _, fit in fits[fits["quantity"] == q].iterrows():
            sign = "<" if fit["beta_sign"] == "negative" else ">"
            if fit["status"] == "fitted" and len(chi):
                ax.plot(chi, fitlib.eq13(chi, fit["eps0"], fit["alpha"], fit["beta"]),
                        "-" if sign == "<" else ":", color="C1", lw=1,
                        label=f"our Eq. 13 fit, β {sign} 0")
            elif fit["status"] != "fitted":
                unfitted.setdefault(fit_failure(fit["status"]), []).append(f"β {sign} 0")
        draw_paper_eq13(ax, paper, q, *chi_range(finite))
        if unfitted:
            # above the plateau at ε₀ that the curves run along at low force ratios
            corner_note(ax, "\n".join(f"no Eq. 13 fit with {' or '.join(signs)}:\n{reason}"
                                      for reason, signs in unfitted.items()), y=0.14)
        ax.legend(fontsize=7, loc="upper left", title=seed_spread_note(by_size["n_seeds"]),
                  title_fontsize=7)
    label_axes(axes, statistic)
    fig.tight_layout()
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.by_size), pd.read_csv(smk.input.fits),
                pd.read_csv(smk.input.paper), smk.params.settings["statistic"]), smk.output)

