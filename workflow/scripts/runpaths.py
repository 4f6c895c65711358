"""A run's folder below results/<study>/runs/: built and read here only.

    [variant~<name>/][<scene.key>~<value>/ ...]d_um~<size>/seed~<seed>

One `<scene.key>~<value>` segment per scene key the study sweeps (grid.sweep), in the study's
order, e.g. material.hamaker_j~6.5e-20/d_um~10/seed~1; a study that sweeps nothing has none.
It is the spelling of the wildcard pattern common.smk's RUN gives the rules, and every
script reads a run's size, seed, variant and swept values back from its path (parse_run,
parse_sweep), never from a side table (tests/workflow/test_runpaths.py checks both agree).
"""
import re

RUN_RE = re.compile(r"(?:variant~(?P<variant>[A-Za-z0-9_.+-]+)/)?"
                    r"(?P<sweep>(?:[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)+~[A-Za-z0-9_.+-]+/)*)"
                    r"d_um~(?P<d_um>[0-9.eE+-]+)/seed~(?P<seed>[0-9]+)(?:/|$)")
SWEEP_SEGMENT = re.compile(r"(?P<key>[^~/]+)~(?P<value>[^/]+)/")
# The spelling of a swept value: what a path segment (and a Snakemake wildcard) may hold.
VALUE_SPELLING = re.compile(r"^[A-Za-z0-9_.+-]+$")


def format_size(d_um):
    """The wildcard spelling of a size in µm: 1000, 50, 2.5."""
    return f"{float(d_um):g}"


def format_value(value):
    """The spelling of a swept scene value in a path: 6.5e-20, 2500, 0.3, true, clip."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return f"{float(value):.12g}"
    return str(value)


def read_value(text):
    """A swept value read back from its spelling: int, float, bool or the text itself."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text, text)


def run_subdir(d_um, seed, variant_name=None, sweep=()):
    """The run folder below results/<study>/runs/; `sweep`: (key, value) pairs in study order."""
    sub = "".join(f"{k}~{format_value(v)}/" for k, v in sweep)
    sub += f"d_um~{format_size(d_um)}/seed~{int(seed)}"
    return sub if variant_name is None else f"variant~{variant_name}/{sub}"


def _match(path):
    m = RUN_RE.search(str(path))
    if not m:
        raise ValueError(f"{path}: no d_um~<size>/seed~<seed> in the path")
    return m


def parse_run(path):
    """(variant or None, d_um, seed) of the run a path lies in; ValueError if none."""
    m = _match(path)
    return m["variant"], float(m["d_um"]), int(m["seed"])


def parse_sweep(path):
    """The swept scene values of the run a path lies in, {key: value} in path order (empty
    for a study that sweeps nothing); ValueError if the path has no run."""
    return {s["key"]: read_value(s["value"]) for s in SWEEP_SEGMENT.finditer(_match(path)["sweep"])}


def run_of(path):
    """(d_um, seed) of the run a path lies in; ValueError if none."""
    return parse_run(path)[1:]


def run_id(path):
    """The run folder a path lies in, as run_subdir spells it: one key per run."""
    m = _match(path)
    return run_subdir(m["d_um"], m["seed"], m["variant"], list(parse_sweep(path).items()))
