"""The force-ratio study's finding: each point of a Hamaker-constant or density route against
the size route at the same force ratio (forceratiolib), as a table (CSV) and a report section
(Markdown)."""
import os
import sys

import pandas as pd

import forceratiolib
from mdlib import write_atomically


def main(smk):
    sys.stderr = open(smk.log[0], "w")
    agg = pd.read_csv(smk.input.by_size)
    scene_values = dict(smk.params.scene_values)
    result = forceratiolib.compare(agg, scene_values, smk.params.statistic, pd.read_csv(smk.input.paper))
    tmp = smk.output.csv + ".tmp"
    result.to_csv(tmp, index=False)
    write_atomically(smk.output.md, forceratiolib.report(result, scene_values, smk.params.statistic,
                                                         agg["n_seeds"]))
    os.replace(tmp, smk.output.csv)
    print(f"{len(result)} comparisons; " + "; ".join(
        f"{q}: {forceratiolib.verdicts(result, q)}" for q, _ in forceratiolib.RATIOS
        if not result.empty and (result["ratio"] == q).any()), file=sys.stderr)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821  (defined by Snakemake's script: directive)
