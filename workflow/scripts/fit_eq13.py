"""Eq. 13 fitted to (force ratio, porosity) of every run, for chi_v and chi'_v, with both
signs of beta (the paper prints beta > 0 for chi'_v, against its Fig. 12)."""
import math
import sys

import pandas as pd

import fitlib

sys.stderr = open(snakemake.log[0], "w")
runs = pd.read_csv(snakemake.input.runs)
paper = pd.read_csv(snakemake.input.paper)
stat = snakemake.params.statistic

rows = []
for q in ("chi_v", "chi_v_prime"):
    col = f"{q}_{stat}"
    x = runs[col] if col in runs else pd.Series(dtype=float)
    trend = fitlib.spearman_sign(x, runs["porosity"]) if len(x) else 0
    fits = {s: fitlib.fit_eq13(x, runs["porosity"], -1 if s == "negative" else 1)
            if len(x) else {"status": f"not fitted: no column {col}"} for s in ("negative", "positive")}
    supported = fitlib.supported_beta_sign(fits["negative"], fits["positive"], trend) \
        if all("sse" in f for f in fits.values()) else "undetermined (no fit)"
    printed = paper[(paper["quantity"] == q) & (paper["note"].str.startswith("as printed"))]
    for sign, res in fits.items():
        row = {"quantity": q, "statistic": stat, "beta_sign": sign, **res,
               "trend": trend, "supported_sign": supported}
        for name in ("eps0", "alpha", "beta"):
            row[f"paper_{name}"] = float(printed[name].iloc[0]) if len(printed) else math.nan
        rows.append(row)
        print(f"{q} beta {sign}: {res.get('status')}", file=sys.stderr)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
