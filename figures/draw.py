"""The figure rule's script (workflow/rules/figures.smk): draws figures/<wildcards.figure>.py's
figure through its main(snakemake). One script for every figure of the table, so that the rule's
script path holds no wildcard (Snakemake 7.21's --report cannot read such a path)."""
import importlib

importlib.import_module(snakemake.wildcards.figure).main(snakemake)  # noqa: F821  (Snakemake's)
