"""Table II of the paper regenerated: our per-size means (± seed std) beside the paper's.
With swept scene keys (grid.sweep) one row per size and point, the swept values first; the
paper's values stand beside the rows at the scene's own values of the swept keys only."""
import sys

import numpy as np
import pandas as pd

from aggregatelib import at_scene_values
from mdlib import fmt, table

sys.stderr = open(snakemake.log[0], "w")
ours = pd.read_csv(snakemake.input.by_size)
paper = pd.read_csv(snakemake.input.paper)
sweep = list(snakemake.params.sweep)
scene_values = dict(snakemake.params.scene_values)

merged = pd.merge(paper[["d_um", "porosity", "coordination_mean"]].rename(
    columns={"porosity": "porosity_paper", "coordination_mean": "coordination_paper"}),
    ours, on="d_um", how="outer" if not sweep else "right").sort_values([*sweep, "d_um"] if sweep else "d_um")
if sweep:  # the paper's numbers are for its own settings: beside those rows only
    merged = merged.reset_index(drop=True)
    off = ~at_scene_values(merged, scene_values)
    merged.loc[off, ["porosity_paper", "coordination_paper"]] = np.nan
out = pd.DataFrame({**{k: merged[k] for k in sweep}, "d_um": merged["d_um"], "n_seeds": merged.get("n_seeds")})
for q, ref in (("porosity", "porosity_paper"), ("coordination_mean", "coordination_paper")):
    out[q] = merged.get(f"{q}_mean", np.nan)
    out[f"{q}_std"] = merged.get(f"{q}_std", np.nan)
    out[f"{q}_paper"] = merged[ref]
    out[f"{q}_difference"] = out[q] - out[f"{q}_paper"]
out.to_csv(snakemake.output.csv, index=False)

# 1) One row per size (and swept point), ours beside the paper's.
rows = []
for _, r in out.iterrows():
    rows.append([*[fmt(r[k], 4) for k in sweep],
                 fmt(r["d_um"]), fmt(r["porosity"], 3, r["porosity_std"]), fmt(r["porosity_paper"]),
                 fmt(r["porosity_difference"], 2),
                 fmt(r["coordination_mean"], 3, r["coordination_mean_std"]),
                 fmt(r["coordination_mean_paper"]), fmt(r["coordination_mean_difference"], 2),
                 fmt(r["n_seeds"])])
if not sweep:
    text = "Table II, one row per size (ours: mean ± seed std; — where not run):\n\n"
else:
    text = ("Table II, one row per size and point of the sweep (ours: mean ± seed std); the "
            "paper's values beside the rows at the scene's own values of the swept keys ("
            + "; ".join(f"{k}: {', '.join(sorted({fmt(v.get(k), 4) for v in scene_values.values()}))}"
                        for k in sweep) + "), — elsewhere:\n\n")
text += table([*sweep, "d (µm)", "ε (ours)", "ε (paper)", "Δε", "N̄ (ours)", "N̄ (paper)", "ΔN̄", "seeds"], rows)
# 2) The paper's layout: sizes across, paper's and our values in alternate rows (with a
# sweep: the rows at the scene's own values).
layout = out if not sweep else out[at_scene_values(out, scene_values)]
sizes = [fmt(d) for d in layout["d_um"]]
text += "\nTable II in the paper's layout:\n\n" if not sweep else \
    "\nTable II in the paper's layout, at the scene's own values of the swept keys:\n\n"
text += table(["d (µm)", *sizes], [
    ["porosity ε, paper", *[fmt(v) for v in layout["porosity_paper"]]],
    ["porosity ε, ours", *[fmt(v) for v in layout["porosity"]]],
    ["mean coordination N̄, paper", *[fmt(v) for v in layout["coordination_mean_paper"]]],
    ["mean coordination N̄, ours", *[fmt(v) for v in layout["coordination_mean"]]],
])
with open(snakemake.output.md, "w") as fh:
    fh.write(text)
