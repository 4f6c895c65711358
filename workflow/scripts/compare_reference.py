"""The study's per-size means against the paper's numbers, under the study's tolerances."""
import sys

import pandas as pd

import checklib

sys.stderr = open(snakemake.log[0], "w")
table = checklib.compare(pd.read_csv(snakemake.input.by_size), pd.read_csv(snakemake.input.table2),
                         pd.read_csv(snakemake.input.coarse), snakemake.params.checks,
                         require_all=snakemake.params.require_all,
                         seeds=snakemake.params.seeds_by_size)
if snakemake.params.require_settled:
    table = pd.concat([checklib.settled_rows(pd.read_csv(snakemake.input.runs)), table],
                      ignore_index=True)
table.to_csv(snakemake.output.csv, index=False)
with open(snakemake.output.md, "w") as fh:
    fh.write(checklib.to_markdown(table))
print(f"{(table['verdict'] == 'pass').sum()} of {len(table)} checks pass", file=sys.stderr)
