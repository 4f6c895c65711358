"""The axes of the paper's Fig. 12, shared by Fig. 12 and the force-ratio study's figure:
porosity against the van der Waals / weight ratio of Eq. 11 (left) and Eq. 12 (right), log x,
with the paper's Eq. 13 curves."""
import numpy as np

import fitlib  # workflow/scripts/fitlib.py (on PYTHONPATH: workflow/rules/common.smk)

# (quantity in packstat's tables, axis label): Eq. 11 left, Eq. 12 right.
RATIOS = (("chi_v", r"$\chi_v$ (Eq. 11)"), ("chi_v_prime", r"$\chi'_v$ (Eq. 12)"))


def chi_range(values, default=(1e-2, 1e6)):
    """(low, high) of the positive finite force ratios, a decade beyond them on each side,
    for the paper's curves; the paper's range where there are none."""
    x = np.asarray(values, dtype=float)
    x = x[np.isfinite(x) & (x > 0)]
    return (x.min() / 10, x.max() * 10) if len(x) else default


def draw_paper_eq13(ax, paper, quantity, lo, hi):
    """The paper's Eq. 13 curve(s) for one ratio: dashed as printed, dash-dotted where the
    printed sign of β is repaired (paper/reference/eq13.csv's note)."""
    chi = np.logspace(np.log10(lo), np.log10(hi), 300)
    for _, ref in paper[paper["quantity"] == quantity].iterrows():
        printed = str(ref["note"]).startswith("as printed")
        ax.plot(chi, fitlib.eq13(chi, ref["eps0"], ref["alpha"], ref["beta"]),
                "--" if printed else "-.", color="0.4", lw=1,
                label=f"paper's Eq. 13, β = {ref['beta']:g}" + ("" if printed else " (sign repaired)"))


def label_axes(axes, statistic):
    """x labels of the two panels and the shared porosity axis."""
    for ax, (_, label) in zip(axes, RATIOS):
        ax.set_xscale("log")
        ax.set_xlabel(f"force ratio {label}, {statistic} over the sample")
    axes[0].set_ylabel("porosity ε")
