"""The finite-size study's report section and table: ε and N̄ at each N against the smallest
N at the same size, by the width and the height route, with verdicts and wall times
(finitesizelib)."""
import os
import sys

import pandas as pd

import finitesizelib
from mdlib import write_atomically


def main(smk):
    sys.stderr = open(smk.log[0], "w")
    result = finitesizelib.compare(pd.read_csv(smk.input.runs), dict(smk.params.scene))
    tmp = smk.output.csv + ".tmp"
    result.to_csv(tmp, index=False)
    write_atomically(smk.output.md, finitesizelib.report(result))
    os.replace(tmp, smk.output.csv)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821  (defined by Snakemake's script: directive)
