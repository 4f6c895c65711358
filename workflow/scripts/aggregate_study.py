"""Per-run and per-size tables of a study from packstat outputs and packsim provenance."""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

import aggregatelib as agg

SIZE_CLASS_VALUES = ["diameter_lo_d", "diameter_hi_d", "diameter_mean_d", "n_packing", "n_sample",
                     "coordination_mean"]
SIZE_DISTRIBUTION_VALUES = ["n", "d_min_d", "d10_d", "d50_d", "d90_d", "d_max_d", "number_mean_d",
                            "sauter_mean_d", "geometric_std"]

sys.stderr = open(snakemake.log[0], "w")
analyses = list(snakemake.input.analyses)
packings = list(snakemake.input.packings)

runs = agg.run_table(analyses, packings)
sweep = agg.sweep_columns(analyses)  # the swept scene keys (grid.sweep), none otherwise
runs = agg.with_size_classes(runs, analyses)  # per-class N̄ of polydisperse packings


def key(path):
    """A run of this study's reference variant: its folder without the variant."""
    return agg.run_subdir(*agg.run_of(path), None, list(agg.parse_sweep(path).items()))


# Geometric means of the force ratios over the sample (Fig. 12 / Eq. 13 may use them).
row_keys = [agg.run_subdir(r["d_um"], r["seed"], None, [(k, r[k]) for k in sweep])
            for _, r in runs.iterrows()]
for adir in analyses:
    path = Path(adir) / "force_ratios.csv"
    ratios = pd.read_csv(path) if path.is_file() else pd.DataFrame()
    row = np.array([k == key(adir) for k in row_keys])
    for q in ("chi_v", "chi_v_prime", "chi_c", "chi_c_prime"):
        vals = ratios[q].to_numpy(float) if q in ratios else np.array([])
        vals = vals[np.isfinite(vals) & (vals > 0)]
        runs.loc[row, f"{q}_geomean"] = float(np.exp(np.log(vals).mean())) if len(vals) else np.nan
runs.to_csv(snakemake.output.runs, index=False)
agg.by_size(runs, sweep).to_csv(snakemake.output.by_size, index=False)
print(f"{len(runs)} runs, sizes {sorted(runs['d_um'].unique())}"
      + (f", swept {', '.join(sweep)}" if sweep else ""), file=sys.stderr)

agg.curves_by_size(analyses, "rdf.csv", ["r_d"], ["g", "n_within"]).to_csv(snakemake.output.rdf, index=False)
agg.curves_by_size(analyses, "angles.csv", ["theta_deg"], ["pdf"], fill_value=0.0).to_csv(
    snakemake.output.angles, index=False)
agg.curves_by_size(analyses, "coordination.csv", ["c", "coordination"], ["fraction"],
                   fill_value=0.0).to_csv(snakemake.output.coordination, index=False)
agg.curves_by_size(analyses, "force_ratio_pdf.csv", ["quantity", "log10_chi"], ["pdf"],
                   fill_value=0.0).to_csv(snakemake.output.force_ratio_pdf, index=False)
agg.curves_by_size(analyses, "porosity_profile.csv", ["z_d"], ["solid_fraction"]).to_csv(
    snakemake.output.profile, index=False)
# The size classes (their N̄ and diameter ranges) and the particle-size distributions of the
# scene, the packing and the sample, in the packing's mean diameter (packstat).
agg.curves_by_size(analyses, "size_classes.csv", ["class"], SIZE_CLASS_VALUES).to_csv(
    snakemake.output.size_classes, index=False)
agg.curves_by_size(analyses, "size_distribution.csv", ["population"], SIZE_DISTRIBUTION_VALUES).to_csv(
    snakemake.output.size_distribution, index=False)

# Settings and code version of every run, as the packing files record them.
provenance = {}
for packing in packings:
    prov, scene = agg.read_provenance(packing)
    provenance[key(packing)] = {"provenance": prov, "scene_resolved": scene.get("resolved", "")}
with open(snakemake.output.provenance, "w") as fh:
    yaml.safe_dump(provenance, fh, sort_keys=True, allow_unicode=True)
