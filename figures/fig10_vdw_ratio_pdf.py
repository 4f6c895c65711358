"""Fig. 10: PDF of log10 chi_v, the van der Waals force over the particle's weight."""
import pandas as pd

from force_pdf import plot_force_pdfs
from plotlib import save, start

start(snakemake)
save(plot_force_pdfs(pd.read_csv(snakemake.input.pdf), "chi_v", r"$\chi_v$", r"$\chi'_v$"), snakemake.output)
