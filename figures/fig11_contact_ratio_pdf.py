"""Fig. 11: PDF of log10 chi_c, the contact force (normal + tangential) over the weight."""
import pandas as pd

from force_pdf import plot_force_pdfs
from plotlib import save, start

start(snakemake)
save(plot_force_pdfs(pd.read_csv(snakemake.input.pdf), "chi_c", r"$\chi_c$", r"$\chi'_c$"), snakemake.output)
