"""A run's folder below results/<study>/runs/: built and read here only.

    [variant~<name>/]d_um~<size>/seed~<seed>

It is the spelling of Snakemake's Paramspace over the study's grid (common.smk's RUN), and
every script reads a run's size, seed and variant back from its path with run_of, never from
a side table (tests/workflow/test_runpaths.py checks both agree).
"""
import re

RUN_RE = re.compile(r"(?:variant~(?P<variant>[A-Za-z0-9_.+-]+)/)?"
                    r"d_um~(?P<d_um>[0-9.eE+-]+)/seed~(?P<seed>[0-9]+)(?:/|$)")


def format_size(d_um):
    """The wildcard spelling of a size in µm: 1000, 50, 2.5."""
    return f"{float(d_um):g}"


def run_subdir(d_um, seed, variant_name=None):
    """The run folder below results/<study>/runs/."""
    sub = f"d_um~{format_size(d_um)}/seed~{int(seed)}"
    return sub if variant_name is None else f"variant~{variant_name}/{sub}"


def parse_run(path):
    """(variant or None, d_um, seed) of the run a path lies in; ValueError if none."""
    m = RUN_RE.search(str(path))
    if not m:
        raise ValueError(f"{path}: no d_um~<size>/seed~<seed> in the path")
    return m["variant"], float(m["d_um"]), int(m["seed"])


def run_of(path):
    """(d_um, seed) of the run a path lies in; ValueError if none."""
    return parse_run(path)[1:]
