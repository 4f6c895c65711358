"""Fig. 11: PDF of log10 chi_c, the contact force (normal + tangential) over the weight."""
import pandas as pd

from force_pdf import plot_force_pdfs
from plotlib import save, start


def figure(pdf):
    """pdf: force_ratio_pdf_by_size (d_um, quantity, log10_chi, n_seeds, pdf_mean, pdf_std)."""
    return plot_force_pdfs(pdf, "chi_c", r"$\chi_c$", r"$\chi'_c$")


def main(smk):
    start(smk)
    save(figure(pd.read_csv(smk.input.pdf)), smk.output)

