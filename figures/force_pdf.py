"""Figs. 10 and 11: PDFs of log10 of a force ratio (Eq. 11, solid; Eq. 12, dashed), one panel a size."""
import math

from plotlib import no_data, plt, size_label


def plot_force_pdfs(pdf, quantity, label):
    sizes = sorted(pdf["d_um"].unique(), reverse=True)
    ncol = min(2, max(len(sizes), 1))
    nrow = max(math.ceil(len(sizes) / ncol), 1)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.5 * nrow), squeeze=False)
    for ax, d, letter in zip(axes.flat, sizes, "abcdefghijkl"):
        for q, style, name in ((quantity, "-", f"{label} (Eq. 11)"),
                               (quantity + "_prime", "--", f"{label}′ (Eq. 12)")):
            part = pdf[(pdf["d_um"] == d) & (pdf["quantity"] == q)].sort_values("log10_chi")
            if len(part):
                ax.plot(part["log10_chi"], part["pdf_mean"], style, lw=1, label=name)
        if not ax.lines:
            no_data(ax)
        ax.set_title(f"({letter}) {size_label(d)}", fontsize=9)
        ax.set_xlabel(f"log10 {label}")
        ax.set_ylabel(f"P(log10 {label})")
    for ax in list(axes.flat)[len(sizes):]:
        ax.set_visible(False)
    if sizes:
        axes.flat[0].legend()
    fig.tight_layout()
    return fig
