"""The study's per-size means against the paper's numbers, under the study's tolerances
(with grid.sweep: the rows at the scene's own values of the swept keys)."""
import sys

import pandas as pd

import checklib
from aggregatelib import at_scene_values

sys.stderr = open(snakemake.log[0], "w")
by_size = pd.read_csv(snakemake.input.by_size)
if snakemake.params.sweep:  # the paper's numbers apply at the scene's own values of the swept keys
    by_size = by_size[at_scene_values(by_size, dict(snakemake.params.scene_values))].drop(
        columns=list(snakemake.params.sweep))
table = checklib.compare(by_size, pd.read_csv(snakemake.input.table2),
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
