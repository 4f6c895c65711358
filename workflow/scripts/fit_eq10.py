"""Eq. 10 fitted to (porosity, mean coordination) of every run, for each critical separation."""
import math
import sys

import pandas as pd

import fitlib

sys.stderr = open(snakemake.log[0], "w")
runs = pd.read_csv(snakemake.input.runs)
paper = pd.read_csv(snakemake.input.paper)

rows = []
for c in snakemake.params.separations:
    col = fitlib.coordination_column(runs.columns, c)
    if col is None and math.isclose(c, snakemake.params.contact_separation):
        col = "coordination_mean"
    if col is None:
        res = {"status": f"not fitted: no coordination column for c = {c:g}", "n_points": 0}
    else:
        res = fitlib.fit_eq10(runs["porosity"], runs[col])
    ref = paper[(paper["c"] - c).abs() < 1e-9]
    for name in ("N0", "m", "n"):
        res[f"paper_{name}"] = float(ref[name].iloc[0]) if len(ref) else math.nan
    res["paper_source"] = ref["source"].iloc[0] if len(ref) else ""
    rows.append({"c": c, **res})
    print(f"c = {c:g}: {res['status']}", file=sys.stderr)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
