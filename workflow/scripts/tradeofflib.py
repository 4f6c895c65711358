"""The speed/accuracy trade-off: every variant of a study against its reference variant.

Per size and variant (means over seeds): porosity and mean coordination and their
differences from the reference's, the distance of g(r) from the reference's (RMS and L1 of
the difference over r in `rdf_range_d`, in diameters), the total variation distance of the
coordination distribution at the contact separation, steps and wall time (packsim
provenance `steps`, `wall_time_s`) and the speed-ups steps_ref / steps and wall_ref / wall.

A variant is *within tolerance* at a size when, for porosity and for mean coordination,
|difference of the seed means| <= the study's threshold and, with two or more reference
seeds, also <= the reference's seed std (ddof 1), and all its runs settled. The recommended
setting at a size is the cheapest (least mean wall time) candidate within tolerance. A size
without the reference has no comparison: the table says so and names the reason (the
reference variant's `note`); nothing is estimated in its place.
"""
import itertools
import math
from pathlib import Path

import numpy as np
import pandas as pd

import aggregatelib as agg
from mdlib import fmt, table
from runpaths import parse_run

def variant_of(path):
    """The variant of the run a path lies in (runpaths.parse_run); ValueError if none."""
    variant = parse_run(path)[0]
    if variant is None:
        raise ValueError(f"{path}: no variant~<name>/ in the path")
    return variant


def size_key(d):
    return f"{float(d):g}"


def load_runs(analysis_dirs, packings):
    """One row per run: variant, d_um, seed, summary.csv columns, prov_* provenance."""
    frames = []
    for name in sorted({variant_of(a) for a in analysis_dirs}):
        a = [p for p in analysis_dirs if variant_of(p) == name]
        p = [q for q in packings if variant_of(q) == name]
        frames.append(agg.run_table(a, p).assign(variant=name))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["variant", "d_um", "seed"])


def load_curves(analysis_dirs, contact_separation):
    """{(variant, d_um, seed): (rdf Series g by r_d, coordination Series fraction by k)}."""
    curves = {}
    for adir in analysis_dirs:
        d_um, seed = agg.run_of(adir)
        rdf = pd.read_csv(Path(adir) / "rdf.csv")
        cn = pd.read_csv(Path(adir) / "coordination.csv")
        cn = cn[np.isclose(cn["c"], contact_separation)]
        curves[(variant_of(adir), d_um, seed)] = (
            pd.Series(rdf["g"].to_numpy(float), index=rdf["r_d"].round(6)),
            pd.Series(cn["fraction"].to_numpy(float), index=cn["coordination"].astype(int)))
    return curves


def mean_curve(series):
    """Mean over seeds of curves on (possibly different) grids; a missing bin counts as 0."""
    if not series:
        return pd.Series(dtype=float)
    return pd.concat(series, axis=1).fillna(0.0).mean(axis=1).sort_index()


def rdf_distance(g, g_ref, r_range):
    """(RMS, L1) of g - g_ref over r_range (L1 = sum |dg| dr, in d); NaN without overlap."""
    both = pd.concat([g, g_ref], axis=1, join="inner").dropna()
    both = both[(both.index >= r_range[0]) & (both.index <= r_range[1])]
    if len(both) < 2:
        return math.nan, math.nan
    diff = both.iloc[:, 0].to_numpy() - both.iloc[:, 1].to_numpy()
    dr = float(np.median(np.diff(both.index.to_numpy(float))))
    return float(np.sqrt(np.mean(diff ** 2))), float(np.sum(np.abs(diff)) * dr)


def tvd(p, q):
    """Total variation distance of two distributions (missing values count as 0)."""
    if p.empty or q.empty:
        return math.nan
    both = pd.concat([p, q], axis=1).fillna(0.0)
    return 0.5 * float(np.abs(both.iloc[:, 0] - both.iloc[:, 1]).sum())


def _seed_noise(curves, key_fn, dist):
    """Mean distance between two single seeds of the same runs (NaN for one seed)."""
    values = [dist(key_fn(a), key_fn(b)) for a, b in itertools.combinations(curves, 2)]
    values = [v for v in values if math.isfinite(v)]
    return float(np.mean(values)) if values else math.nan


def _std(values):
    return float(np.std(values, ddof=1)) if len(values) > 1 else math.nan


def _summaries(runs, curves):
    """Per (variant, size key): seed means, stds, costs and mean curves."""
    out = {}
    for (name, d_um), part in runs.groupby(["variant", "d_um"]):
        keys = [(name, d_um, int(s)) for s in part["seed"]]
        rdfs = [curves[k][0] for k in keys if k in curves]
        cns = [curves[k][1] for k in keys if k in curves]
        reasons = sorted(set(str(r) for r in part["prov_stop_reason"]))
        out[(name, size_key(d_um))] = {
            "n_seeds": len(part),
            "settled": reasons == ["settled"],
            "stop_reasons": ";".join(reasons),
            "time_step_s": float(pd.to_numeric(part["prov_time_step_s"]).mean()),
            "steps_mean": float(pd.to_numeric(part["prov_steps"]).mean()),
            "wall_time_s_mean": float(pd.to_numeric(part["prov_wall_time_s"]).mean()),
            "porosity_mean": float(part["porosity"].mean()),
            "porosity_std": _std(part["porosity"]),
            "coordination_mean_mean": float(part["coordination_mean"].mean()),
            "coordination_mean_std": _std(part["coordination_mean"]),
            "_rdf": mean_curve(rdfs), "_cn": mean_curve(cns), "_rdfs": rdfs, "_cns": cns,
        }
    return out


COLUMNS = ["d_um", "variant", "knob", "value", "default", "candidate", "status", "n_seeds",
           "settled", "stop_reasons", "time_step_s", "steps_mean", "wall_time_s_mean",
           "porosity_mean", "porosity_std", "coordination_mean_mean", "coordination_mean_std",
           "porosity_difference", "coordination_difference", "reference_n_seeds",
           "reference_porosity_std", "reference_coordination_std", "rdf_rms", "rdf_l1",
           "coordination_tvd", "reference_rdf_rms_between_seeds",
           "reference_coordination_tvd_between_seeds", "steps_speedup", "wall_speedup",
           "steps_speedup_vs_baseline", "wall_speedup_vs_baseline", "porosity_within",
           "coordination_within", "within", "note"]


def _within(diff, threshold, ref_std, ref_n):
    if not math.isfinite(diff):
        return False
    ok = abs(diff) <= threshold
    if ref_n >= 2 and math.isfinite(ref_std):
        ok = ok and abs(diff) <= ref_std
    return bool(ok)


def compare(runs, curves, settings):
    """The trade-off table (COLUMNS): one row per size and variant, run or not."""
    s = _summaries(runs, curves)
    ref_name, base_name = settings["reference"], settings.get("baseline")
    thr = settings["thresholds"]
    r_range = settings["rdf_range_d"]
    rows = []
    for d_um in sorted(settings["sizes"]):
        key = size_key(d_um)
        ref = s.get((ref_name, key))
        base = s.get((base_name, key)) if base_name else None
        ref_note = next((v.get("note") for v in settings["variants"] if v["name"] == ref_name), None)
        if ref is not None:
            noise_rdf = _seed_noise(ref["_rdfs"], lambda c: c, lambda a, b: rdf_distance(a, b, r_range)[0])
            noise_cn = _seed_noise(ref["_cns"], lambda c: c, tvd)
        for v in settings["variants"]:
            name = v["name"]
            row = {"d_um": float(d_um), "variant": name, "knob": v.get("knob") or "",
                   "value": v.get("value"), "default": bool(v.get("default")),
                   "candidate": v.get("candidate", True) is not False, "note": v.get("note") or ""}
            mine = s.get((name, key))
            if mine is None:
                # A variant limited to other sizes (its `sizes`, studylib.variant_sizes) is left
                # out here by design; any other missing result is a run the study still owes.
                runs_here = key in {size_key(w) for w in v.get("sizes", settings["sizes"])}
                row["status"] = "not run" if runs_here else "left out at this size"
                rows.append(row)
                continue
            row.update({k: val for k, val in mine.items() if not k.startswith("_")})
            if ref is None:
                row["status"] = "no reference at this size"
                row["note"] = (f"{ref_name} not run at {key} µm"
                               + (f": {ref_note}" if ref_note else ""))
                rows.append(row)
                continue
            row["status"] = "reference" if name == ref_name else "compared"
            row["porosity_difference"] = mine["porosity_mean"] - ref["porosity_mean"]
            row["coordination_difference"] = mine["coordination_mean_mean"] - ref["coordination_mean_mean"]
            row["reference_n_seeds"] = ref["n_seeds"]
            row["reference_porosity_std"] = ref["porosity_std"]
            row["reference_coordination_std"] = ref["coordination_mean_std"]
            row["rdf_rms"], row["rdf_l1"] = rdf_distance(mine["_rdf"], ref["_rdf"], r_range)
            row["coordination_tvd"] = tvd(mine["_cn"], ref["_cn"])
            row["reference_rdf_rms_between_seeds"] = noise_rdf
            row["reference_coordination_tvd_between_seeds"] = noise_cn
            row["steps_speedup"] = ref["steps_mean"] / mine["steps_mean"]
            row["wall_speedup"] = ref["wall_time_s_mean"] / mine["wall_time_s_mean"]
            if base is not None:
                row["steps_speedup_vs_baseline"] = base["steps_mean"] / mine["steps_mean"]
                row["wall_speedup_vs_baseline"] = base["wall_time_s_mean"] / mine["wall_time_s_mean"]
            row["porosity_within"] = _within(row["porosity_difference"], thr["porosity"],
                                             ref["porosity_std"], ref["n_seeds"])
            row["coordination_within"] = _within(row["coordination_difference"],
                                                 thr["coordination_mean"],
                                                 ref["coordination_mean_std"], ref["n_seeds"])
            row["within"] = row["porosity_within"] and row["coordination_within"] and mine["settled"]
            rows.append(row)
    return pd.DataFrame(rows, columns=COLUMNS)


def recommend(table_):
    """Per size: the cheapest candidate within tolerance, or why there is none."""
    out = []
    for d_um, part in table_.groupby("d_um", sort=True):
        ref = part[part["status"] == "reference"]
        if ref.empty:
            notes = part.loc[part["status"] == "no reference at this size", "note"]
            why = notes.iloc[0] if len(notes) else "the reference variant was not run at this size"
            out.append({"d_um": d_um, "variant": None, "reason": f"no comparison: {why}"})
            continue
        ok = part[(part["status"].isin(["compared", "reference"])) & part["candidate"].astype(bool)
                  & ((part["status"] == "reference") | part["within"].fillna(False).astype(bool))]
        best = ok.sort_values(["wall_time_s_mean", "steps_mean"]).iloc[0]
        reason = ("nothing cheaper is within tolerance" if best["status"] == "reference"
                  else "cheapest candidate within tolerance")
        if not bool(ref["settled"].iloc[0]):
            reason += "; the reference itself did not settle"
        out.append({"d_um": d_um, "variant": best["variant"], "reason": reason})
    return pd.DataFrame(out, columns=["d_um", "variant", "reason"])


def _settings_text(v):
    items = v.get("set") or {}
    return ", ".join(f"`{k}={val}`" for k, val in items.items()) or "(the study's settings)"


def _diff(value, spread):
    return fmt(value, 2) + (f" (ref. spread {fmt(spread, 2)})" if isinstance(spread, float)
                             and math.isfinite(spread) else "")


def to_markdown(table_, rec, settings):
    """Recommended settings per size, then every variant, then what is missing and why."""
    by_name = {v["name"]: v for v in settings["variants"]}
    thr = settings["thresholds"]
    ref_name, base_name = settings["reference"], settings.get("baseline")
    lo, hi = settings["rdf_range_d"]
    text = (f"Each variant against the reference variant `{ref_name}` at the same size (means "
            f"over seeds {settings['seeds']}). Within tolerance: |Δε| ≤ {thr['porosity']:g} and "
            f"|ΔN̄| ≤ {thr['coordination_mean']:g}, and with two or more reference seeds also "
            f"within the reference's seed std; every run settled. g(r): RMS of the difference "
            f"over r ∈ [{lo:g}, {hi:g}] d; coordination: total variation distance at c = "
            f"{settings['contact_separation']:g}. Speed-up = reference / variant (steps; wall "
            f"time of the runs as they ran, sharing the machine)"
            + (f"; also against the baseline `{base_name}`" if base_name else "") + ".\n\n")
    text += f"Study overrides under every variant: {_settings_text({'set': settings.get('overrides')})}.\n\n"
    rows = []
    for _, r in rec.iterrows():
        if r["variant"] is None:
            rows.append([fmt(r["d_um"]), "—", "—", "—", "—", "—", "—", "—", "—",
                         *(["—"] if base_name else []), r["reason"]])
            continue
        t = table_[(table_["d_um"] == r["d_um"]) & (table_["variant"] == r["variant"])].iloc[0]
        rows.append([fmt(r["d_um"]), f"`{r['variant']}`", _settings_text(by_name[r["variant"]]),
                     _diff(t["porosity_difference"], t["reference_porosity_std"]),
                     _diff(t["coordination_difference"], t["reference_coordination_std"]),
                     fmt(t["rdf_rms"], 2), fmt(t["coordination_tvd"], 2),
                     fmt(t["steps_speedup"], 3), fmt(t["wall_speedup"], 3),
                     *([f"{fmt(t['steps_speedup_vs_baseline'], 3)} / {fmt(t['wall_speedup_vs_baseline'], 3)}"]
                       if base_name else []),
                     r["reason"]])
    text += "Recommended settings:\n\n"
    text += table(["d (µm)", "variant", "its settings", "Δε", "ΔN̄", "g(r) RMS", "coord. TVD",
                   "speed-up (steps)", "speed-up (wall)",
                   *([f"speed-up vs `{base_name}` (steps / wall)"] if base_name else []),
                   "why"], rows)
    text += "\nEvery variant:\n\n"
    rows = []
    for _, t in table_.iterrows():
        if t["status"] in ("not run", "left out at this size"):
            continue
        rows.append([fmt(t["d_um"]), f"`{t['variant']}`" + (" (default)" if t["default"] else ""),
                     t["knob"] or "—", fmt(t["value"]), fmt(t["n_seeds"]),
                     fmt(t["porosity_mean"], 4, t["porosity_std"]),
                     fmt(t["coordination_mean_mean"], 3, t["coordination_mean_std"]),
                     fmt(t["porosity_difference"], 2), fmt(t["coordination_difference"], 2),
                     fmt(t["rdf_rms"], 2), fmt(t["coordination_tvd"], 2), fmt(t["time_step_s"], 3),
                     fmt(t["steps_mean"], 6), fmt(t["wall_time_s_mean"], 3),
                     fmt(t["steps_speedup"], 3), fmt(t["wall_speedup"], 3),
                     {True: "yes", False: "no"}.get(t["within"], "—") if t["status"] == "compared"
                     else ("reference" if t["status"] == "reference" else t["status"]),
                     t["stop_reasons"]])
    text += table(["d (µm)", "variant", "knob", "value", "seeds", "ε", "N̄", "Δε", "ΔN̄",
                   "g(r) RMS", "coord. TVD", "dt (s)", "steps", "wall (s)", "speed-up (steps)",
                   "speed-up (wall)", "within", "stop"], rows)
    noise = table_[(table_["status"] == "reference")
                   & np.isfinite(table_["reference_rdf_rms_between_seeds"].astype(float))]
    if len(noise):
        text += "\nSeed-to-seed noise of the reference (two single seeds, mean over pairs): "
        text += "; ".join(f"{fmt(r['d_um'])} µm: g(r) RMS {fmt(r['reference_rdf_rms_between_seeds'], 2)}, "
                          f"coord. TVD {fmt(r['reference_coordination_tvd_between_seeds'], 2)}"
                          for _, r in noise.iterrows()) + ".\n"
    missing = table_[table_["status"].isin(["not run", "no reference at this size",
                                            "left out at this size"])]
    if len(missing):
        text += "\nComparisons not made:\n\n"
        for (d_um, status), part in missing.groupby(["d_um", "status"], sort=True):
            # each variant with its own note, so that a note is never read as the group's
            names = ", ".join(f"`{n}`" + (f" ({note})" if note else "")
                              for n, note in zip(part["variant"], part["note"]))
            text += f"- {fmt(d_um)} µm, {status}: {names}\n"
    return text
