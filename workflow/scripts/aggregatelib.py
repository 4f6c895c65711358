"""Collecting packstat outputs and packsim provenance over the runs of a study.

Run folders are self-describing (.../d_um~100/seed~2/..., runpaths.py): size and seed are
read from the path, never from a side table. Per-size statistics are the mean and the sample
standard deviation (ddof = 1; empty for a single seed) over seeds.
"""
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

from runpaths import run_of, run_subdir  # noqa: F401  (the one reader and builder of run paths)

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


def run_table(analysis_dirs, packings):
    """One row per run: d_um, seed, packstat's summary.csv, and provenance columns."""
    prov_by_run = {run_of(p): read_provenance(p)[0] for p in packings}
    rows = []
    for adir in analysis_dirs:
        d_um, seed = run_of(adir)
        summary = pd.read_csv(Path(adir) / "summary.csv")
        if len(summary) != 1:
            raise ValueError(f"{adir}/summary.csv: expected one row, found {len(summary)}")
        row = {"d_um": d_um, "seed": seed, **summary.iloc[0].to_dict()}
        prov = prov_by_run.get((d_um, seed), {})
        for key in PROVENANCE_KEYS:
            row[f"prov_{key}"] = prov.get(key)
        rows.append(row)
    return pd.DataFrame(rows).sort_values(["d_um", "seed"]).reset_index(drop=True)


def by_size(runs):
    """Per-size mean and std over seeds of every numeric packstat column."""
    numeric = [c for c in runs.columns
               if c not in ("d_um", "seed") and not c.startswith("prov_")
               and pd.api.types.is_numeric_dtype(runs[c])]
    g = runs.groupby("d_um")
    out = pd.DataFrame({"d_um": sorted(runs["d_um"].unique())}).set_index("d_um")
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
        frames.append(df)
    columns = ["d_um", *keys, "n_seeds"] + [f"{v}_{s}" for v in values for s in ("mean", "std")]
    if not frames:
        return pd.DataFrame(columns=columns)
    df = pd.concat(frames, ignore_index=True)
    if fill_value is not None:
        full = []
        for d_um, part in df.groupby("d_um"):
            index = pd.MultiIndex.from_product(
                [[d_um], part["seed"].unique(), *[part[k].unique() for k in keys]],
                names=["d_um", "seed", *keys])
            full.append(part.set_index(["d_um", "seed", *keys])[values]
                        .reindex(index, fill_value=fill_value).reset_index())
        df = pd.concat(full, ignore_index=True)
    g = df.groupby(["d_um", *keys])
    out = g[values].agg(["mean", "std"])
    out.columns = [f"{v}_{s}" for v, s in out.columns]
    out["n_seeds"] = g["seed"].nunique()
    return out.reset_index()[columns]
