"""Print the check table and fail (non-zero exit) when any value breaches its tolerance."""
import sys

import pandas as pd

import checklib

log = open(snakemake.log[0], "w")
table = pd.read_csv(snakemake.input.csv)
text = open(snakemake.input.md).read()
ok = checklib.passed(table)
verdict = "PASSED" if ok else "FAILED"
message = (f"\nReference check {verdict} ({snakemake.input.csv}):\n\n{text}\n"
           + ("" if ok else "A value is outside its tolerance. Do not widen the tolerance to pass: "
              "find out why (see the report), or record the disagreement.\n"))
for stream in (sys.stdout, log):
    stream.write(message)
    stream.flush()
if not ok:
    sys.exit(1)
with open(snakemake.output[0], "w") as fh:
    fh.write(f"passed: {len(table)} checks within tolerance\n")
