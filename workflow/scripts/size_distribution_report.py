"""The size-distribution study's report section: ε and N̄ overall and per size class at each
width against the monosized packing, and the sample's size distribution beside the scene's
(sizedistlib)."""
import sys

import pandas as pd

import sizedistlib
from mdlib import write_atomically


def main(smk):
    sys.stderr = open(smk.log[0], "w")
    agg = pd.read_csv(smk.input.by_size)
    classes = pd.read_csv(smk.input.size_classes)
    dist = pd.read_csv(smk.input.size_distribution)
    write_atomically(smk.output.md, sizedistlib.report(agg, classes, dist))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821  (defined by Snakemake's script: directive)
