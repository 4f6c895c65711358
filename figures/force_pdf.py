"""Figs. 10 and 11: PDFs of log10 of a force ratio (Eq. 11, solid; Eq. 12, dashed), one panel a
size as in the paper, every panel on the same axes so that the shift with size reads directly."""
import math

from plotlib import no_data, plt, size_label


def plot_force_pdfs(pdf, quantity, label, prime_label):
    """One panel a size; label and prime_label name the Eq. 11 and Eq. 12 ratios (mathtext)."""
    sizes = sorted(pdf["d_um"].unique(), reverse=True)
    ncol = min(2 if len(sizes) <= 4 else 3, max(len(sizes), 1))  # the paper: 2 x 2 for 4 sizes
    nrow = max(math.ceil(len(sizes) / ncol), 1)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.3 * nrow + 0.4), squeeze=False,
                             sharex=True, sharey=True)
    for ax, d, letter in zip(axes.flat, sizes, "abcdefghijkl"):
        for q, style, name in ((quantity, "-", f"$\\chi$ = {label} (Eq. 11)"),
                               (quantity + "_prime", "--", f"$\\chi$ = {prime_label} (Eq. 12)")):
            part = pdf[(pdf["d_um"] == d) & (pdf["quantity"] == q)].sort_values("log10_chi")
            if len(part):
                ax.plot(part["log10_chi"], part["pdf_mean"], style, color="k", lw=1, label=name)
        if not ax.lines:
            no_data(ax, size_label(d))
        ax.set_title(f"({letter}) {size_label(d)}", fontsize=9)
    if not sizes:
        no_data(axes[0, 0], quantity, "no force ratios in any sample")
    # Shared axes: x labels under the lowest panel of each column, one y label per row.
    for k in range(max(len(sizes), 1), nrow * ncol):
        axes.flat[k].set_visible(False)
    for col in range(ncol):
        lowest = max(r for r in range(nrow) if r * ncol + col < max(len(sizes), 1))
        axes[lowest, col].xaxis.set_tick_params(labelbottom=True)
        axes[lowest, col].set_xlabel(r"$\log_{10} \chi$")
    for ax in axes[:, 0]:
        ax.set_ylabel(r"$P(\log_{10} \chi)$")  # the legend says which χ
    if sizes and any(ax.lines for ax in axes.flat):
        next(ax for ax in axes.flat if ax.lines).legend(fontsize=7)
    fig.tight_layout()
    return fig
