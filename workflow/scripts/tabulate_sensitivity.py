"""The sensitivity table and its Markdown (sensitivitylib) from the trade-off comparison and
the baseline runs' analyses."""
import sys

import pandas as pd

import sensitivitylib as sl

sys.stderr = open(snakemake.log[0], "w")
tradeoff = pd.read_csv(snakemake.input.tradeoff)
reference = pd.read_csv(snakemake.input.reference)
tab = sl.sensitivity_table(tradeoff, list(snakemake.input.baseline_analyses),
                           snakemake.params.analysis, reference)
tab.to_csv(snakemake.output.csv, index=False)
with open(snakemake.output.md, "w") as fh:
    fh.write(sl.to_markdown(tab, tradeoff, reference))
print(f"{len(tab)} factor rows at sizes {sorted(tab['d_um'].unique())}", file=sys.stderr)
