"""Print the check table and fail (non-zero exit) when any value breaches its tolerance, or
when the study asks for a reference at every size (reference.require_all) and one has none."""
import sys

import pandas as pd

import checklib

log = open(snakemake.log[0], "w")
table = pd.read_csv(snakemake.input.csv)
text = open(snakemake.input.md).read()
reason = checklib.failure_reason(table)
verdict = "PASSED" if reason is None else "FAILED"
no_ref = "".join(f"  {line}\n" for line in checklib.no_reference_lines(table))
message = (f"\nReference check {verdict} ({snakemake.input.csv}):\n\n{text}\n" + no_ref
           + ("" if reason is None else reason + "\n"))
for stream in (sys.stdout, log):
    stream.write(message)
    stream.flush()
if reason is not None:
    sys.exit(1)
checked = int((table["verdict"] != checklib.NO_REFERENCE).sum())
with open(snakemake.output[0], "w") as fh:
    fh.write(f"passed: {checked} checks within tolerance, {len(table) - checked} with no reference at their size\n")
