"""The trade-off table: every variant of the study against its reference variant, per size."""
import sys

import tradeofflib as tl

sys.stderr = open(snakemake.log[0], "w")
settings = snakemake.params.settings
analyses = list(snakemake.input.analyses)
runs = tl.load_runs(analyses, list(snakemake.input.packings))
curves = tl.load_curves(analyses, settings["contact_separation"])
table = tl.compare(runs, curves, settings)
rec = tl.recommend(table)
table.to_csv(snakemake.output.csv, index=False)
with open(snakemake.output.md, "w") as fh:
    fh.write(tl.to_markdown(table, rec, settings))
print(f"{len(runs)} runs of {runs['variant'].nunique()} variants; recommended:\n"
      f"{rec.to_string(index=False)}", file=sys.stderr)
