"""Fig. 9: mean coordination against porosity for several critical separations (seed means,
± 1 seed std), with our Eq. 10 fit where one was made (solid, over the porosities of our runs;
a note says why not otherwise), the paper's Table II points and its Eq. 10 at c = 1.005
(dashed, over the porosities of Table II)."""
import numpy as np
import pandas as pd
from matplotlib.legend_handler import HandlerTuple

from plotlib import corner_note, errorbar_or_plot, errorbar_std, fit_failure, plt, save, seed_spread_note, start

import fitlib  # workflow/scripts/fitlib.py (on PYTHONPATH: workflow/rules/common.smk)


def span(values, n=200):
    """Porosities from the smallest to the largest of the data: a fit is not drawn beyond them."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return np.linspace(values.min(), values.max(), n) if len(values) else np.array([])


def figure(by_size, fits, paper_eq10, table2):
    """by_size: summary_by_size; fits: our eq10.csv; paper_eq10: paper/reference/eq10.csv;
    table2: paper/reference/table2.csv (the paper's ε and N̄ at c = 1.005)."""
    fig, ax = plt.subplots(figsize=(4.8, 3.6))
    ours_eps = span(by_size["porosity_mean"])
    unfitted = {}  # reason -> critical separations, one note line each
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
            handle += ax.plot(ours_eps, fitlib.eq10(ours_eps, fit["N0"], fit["m"], fit["n"]), "-",
                              color=colour, lw=1)
        else:
            unfitted.setdefault(fit_failure(fit["status"]), []).append(f"{c:g}")
        handles.append(tuple(handle))
        labels.append(f"c = {c:g}")
    handles += ax.plot(table2["porosity"], table2["coordination_mean"], "s", ms=5, mfc="none",
                       color="0.3")
    labels.append("paper, Table II (c = 1.005)")
    paper_eps = span(table2["porosity"])
    for _, ref in paper_eq10.iterrows():
        handles += ax.plot(paper_eps, fitlib.eq10(paper_eps, ref["N0"], ref["m"], ref["n"]), "--",
                           color="0.3", lw=1)
        labels.append(f"paper's Eq. 10, c = {ref['c']:g}")
    if unfitted:
        corner_note(ax, "\n".join(f"no Eq. 10 fit at c = {', '.join(cs)}: {reason}"
                                  for reason, cs in unfitted.items()), loc="lower left")
    ax.set_xlabel("porosity ε")
    ax.set_ylabel("mean coordination number N̄")
    title = "ours: points" + (" and Eq. 10 fit" if fits["status"].eq("fitted").any() else "")
    ax.legend(handles, labels, handler_map={tuple: HandlerTuple(ndivide=None)}, fontsize=7,
              title=f"{title}\n({seed_spread_note(by_size['n_seeds'])})", title_fontsize=7)
    return fig


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.by_size), pd.read_csv(smk.input.fits),
                pd.read_csv(smk.input.paper), pd.read_csv(smk.input.table2)), smk.output)

