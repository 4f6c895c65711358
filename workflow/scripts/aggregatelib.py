"""Collecting packstat outputs and packsim provenance over the runs of a study.

Run folders are self-describing (.../d_um~100/seed~2/..., runpaths.py): size, seed and the
values of any swept scene key (material.hamaker_j~6.5e-20/...) are read from the path, never
from a side table. Per-size statistics are the mean and the sample standard deviation
(ddof = 1; empty for a single seed) over seeds, per size and point of the sweep: a study with
grid.sweep gets one column per swept key, named by the key, before d_um; one without gets
exactly the tables it always had.
"""
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

from runpaths import parse_sweep, run_id, run_of, run_subdir  # noqa: F401  (the one reader and builder of run paths)

PROVENANCE_KEYS = ["version", "git_revision", "compiler", "threads", "wall_time_s", "steps",
                   "simulated_time_s", "time_step_s", "integrator", "stop_reason",
                   "particle_steps_per_s", "state_hash"]


def _plain(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    return v


def read_provenance(packing):
    """Provenance and scene attributes of a packing file as plain Python values."""
    with h5py.File(packing, "r") as f:
        prov = {k: _plain(v) for k, v in f["provenance"].attrs.items()} if "provenance" in f else {}
        scene = {k: _plain(v) for k, v in f["scene"].attrs.items()} if "scene" in f else {}
    return prov, scene


def sweep_columns(paths):
    """The swept scene keys of a study's runs, as its paths name them (none: [])."""
    keys = []
    for p in paths:
        keys += [k for k in parse_sweep(p) if k not in keys]
    return keys


def run_table(analysis_dirs, packings):
    """One row per run: the swept keys' values (grid.sweep only), d_um, seed, packstat's
    summary.csv, and provenance columns."""
    prov_by_run = {run_id(p): read_provenance(p)[0] for p in packings}
    keys = sweep_columns(analysis_dirs)
    rows = []
    for adir in analysis_dirs:
        d_um, seed = run_of(adir)
        summary = pd.read_csv(Path(adir) / "summary.csv")
        if len(summary) != 1:
            raise ValueError(f"{adir}/summary.csv: expected one row, found {len(summary)}")
        row = {**parse_sweep(adir), "d_um": d_um, "seed": seed, **summary.iloc[0].to_dict()}
        prov = prov_by_run.get(run_id(adir), {})
        for key in PROVENANCE_KEYS:
            row[f"prov_{key}"] = prov.get(key)
        rows.append(row)
    table = pd.DataFrame(rows).sort_values([*keys, "d_um", "seed"]).reset_index(drop=True)
    table.attrs["sweep"] = keys
    return table


def by_size(runs, sweep=None):
    """Per-size (and per swept point) mean and std over seeds of every numeric packstat
    column. `sweep`: the swept keys (default: runs.attrs['sweep'], none)."""
    keys = list(runs.attrs.get("sweep", []) if sweep is None else sweep)
    numeric = [c for c in runs.columns
               if c not in ("d_um", "seed", *keys) and not c.startswith("prov_")
               and pd.api.types.is_numeric_dtype(runs[c])]
    if not keys:
        g = runs.groupby("d_um")
        out = pd.DataFrame({"d_um": sorted(runs["d_um"].unique())}).set_index("d_um")
    else:
        g = runs.groupby([*keys, "d_um"], sort=True)
        out = pd.DataFrame(index=g.size().index)
    out["n_seeds"] = g["seed"].count()
    for c in numeric:
        out[f"{c}_mean"] = g[c].mean()
        out[f"{c}_std"] = g[c].std(ddof=1)
    return out.reset_index()


def curves_by_size(analysis_dirs, filename, keys, values, fill_value=None):
    """Mean and std over seeds of a per-run curve (e.g. rdf.csv: keys r_d, values g).

    With fill_value (e.g. 0 for histograms), a bin one seed lacks counts as that value
    rather than dropping out of the mean."""
    frames = []
    sweep = sweep_columns(analysis_dirs)
    for adir in analysis_dirs:
        path = Path(adir) / filename
        if not path.is_file():
            continue
        d_um, seed = run_of(adir)
        df = pd.read_csv(path)
        if df.empty:
            continue
        df.insert(0, "seed", seed)
        df.insert(0, "d_um", d_um)
        for i, (k, v) in enumerate(parse_sweep(adir).items()):
            df.insert(i, k, v)
        frames.append(df)
    point = [*sweep, "d_um"]
    columns = [*point, *keys, "n_seeds"] + [f"{v}_{s}" for v in values for s in ("mean", "std")]
    if not frames:
        return pd.DataFrame(columns=columns)
    df = pd.concat(frames, ignore_index=True)
    if fill_value is not None:
        full = []
        for at, part in df.groupby(point if sweep else "d_um"):
            at = at if sweep else (at,)
            index = pd.MultiIndex.from_product(
                [*[[a] for a in at], part["seed"].unique(), *[part[k].unique() for k in keys]],
                names=[*point, "seed", *keys])
            full.append(part.set_index([*point, "seed", *keys])[values]
                        .reindex(index, fill_value=fill_value).reset_index())
        df = pd.concat(full, ignore_index=True)
    g = df.groupby([*point, *keys])
    out = g[values].agg(["mean", "std"])
    out.columns = [f"{v}_{s}" for v, s in out.columns]
    out["n_seeds"] = g["seed"].nunique()
    return out.reset_index()[columns]


def at_scene_values(table, scene_values):
    """Rows of a per-size table (summary_by_size.csv) whose swept keys have the values of the
    study's own scene at that size (common.smk's sweep_scene_values: {size: {key: value}}):
    the rows the paper's Table II and the check apply to. Every row without a sweep."""
    from studylib import format_size, same_value
    if not scene_values:
        return pd.Series(True, index=table.index)
    return pd.Series([all(same_value(r[k], v) for k, v in scene_values.get(format_size(r["d_um"]), {}).items())
                      and format_size(r["d_um"]) in scene_values for _, r in table.iterrows()],
                     index=table.index, dtype=bool)


# packstat's size_classes.csv: the measures of a class that become per-run columns
# <measure>_class_<k> (k = 0 for the smallest diameters), and so per-point seed means.
CLASS_MEASURES = ("coordination_mean", "diameter_mean_d", "n_sample")


def with_size_classes(runs, analysis_dirs):
    """The per-run table with each size class's N̄, mean diameter (in the packing's mean
    diameter) and sample count as columns <measure>_class_<k>, where some run of the study has
    more than one class (a polydisperse packing); a run with one class (monosized) gets none
    (empty). A study whose runs all have one class, or no size_classes.csv, gets `runs` as it
    was: its tables stay byte for byte what they were."""
    classes = {}
    for adir in analysis_dirs:
        path = Path(adir) / "size_classes.csv"
        if path.is_file():
            table = pd.read_csv(path)
            if len(table) > 1:
                classes[run_subdir(*run_of(adir), None, list(parse_sweep(adir).items()))] = table
    if not classes:
        return runs
    sweep = list(runs.attrs.get("sweep", []))
    ids = [run_subdir(r["d_um"], r["seed"], None, [(k, r[k]) for k in sweep]) for _, r in runs.iterrows()]
    n = max(int(t["class"].max()) + 1 for t in classes.values())
    out = runs.copy()
    for k in range(n):
        for m in CLASS_MEASURES:
            values = []
            for i in ids:
                t = classes.get(i)
                row = t[t["class"] == k] if t is not None else t
                values.append(float(row[m].iloc[0]) if row is not None and len(row) else np.nan)
            out[f"{m}_class_{k}"] = values
    out.attrs = dict(runs.attrs)
    return out
