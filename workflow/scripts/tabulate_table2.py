"""Table II of the paper regenerated: our per-size means (± seed std) beside the paper's."""
import sys

import numpy as np
import pandas as pd

from mdlib import fmt, table

sys.stderr = open(snakemake.log[0], "w")
ours = pd.read_csv(snakemake.input.by_size)
paper = pd.read_csv(snakemake.input.paper)

merged = pd.merge(paper[["d_um", "porosity", "coordination_mean"]].rename(
    columns={"porosity": "porosity_paper", "coordination_mean": "coordination_paper"}),
    ours, on="d_um", how="outer").sort_values("d_um")
out = pd.DataFrame({"d_um": merged["d_um"], "n_seeds": merged.get("n_seeds")})
for q, ref in (("porosity", "porosity_paper"), ("coordination_mean", "coordination_paper")):
    out[q] = merged.get(f"{q}_mean", np.nan)
    out[f"{q}_std"] = merged.get(f"{q}_std", np.nan)
    out[f"{q}_paper"] = merged[ref]
    out[f"{q}_difference"] = out[q] - out[f"{q}_paper"]
out.to_csv(snakemake.output.csv, index=False)

# 1) One row per size, ours beside the paper's.
rows = []
for _, r in out.iterrows():
    rows.append([fmt(r["d_um"]), fmt(r["porosity"], 3, r["porosity_std"]), fmt(r["porosity_paper"]),
                 fmt(r["porosity_difference"], 2),
                 fmt(r["coordination_mean"], 3, r["coordination_mean_std"]),
                 fmt(r["coordination_mean_paper"]), fmt(r["coordination_mean_difference"], 2),
                 fmt(r["n_seeds"])])
text = "Table II, one row per size (ours: mean ± seed std; — where not run):\n\n"
text += table(["d (µm)", "ε (ours)", "ε (paper)", "Δε", "N̄ (ours)", "N̄ (paper)", "ΔN̄", "seeds"], rows)
# 2) The paper's layout: sizes across, paper's and our values in alternate rows.
sizes = [fmt(d) for d in out["d_um"]]
text += "\nTable II in the paper's layout:\n\n"
text += table(["d (µm)", *sizes], [
    ["porosity ε, paper", *[fmt(v) for v in out["porosity_paper"]]],
    ["porosity ε, ours", *[fmt(v) for v in out["porosity"]]],
    ["mean coordination N̄, paper", *[fmt(v) for v in out["coordination_mean_paper"]]],
    ["mean coordination N̄, ours", *[fmt(v) for v in out["coordination_mean"]]],
])
with open(snakemake.output.md, "w") as fh:
    fh.write(text)
