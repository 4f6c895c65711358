"""The one-factor-at-a-time sensitivity table (studies with a `sensitivity` section).

Two kinds of factor, both as differences from the baseline (the study's reference variant)
at each size:
- physics: a variant of the scene, run (usually with one seed) and compared with the
  baseline's seed mean; standard error s sqrt(1/n_variant + 1/n_baseline), s the baseline's
  seed std (the variant's own seeds are too few to estimate a spread);
- measurement: the baseline's own packings measured another way (contact criterion c, the
  sample's margins, an interior sphere instead of the slab), read from packstat's
  coordination.csv and sample_sensitivity.csv; paired per seed, standard error the std of
  the per-seed differences / sqrt(n) (NaN for one seed).
`z` = difference / standard error: |z| > 2 is an effect beyond the seed scatter. Beside each
size the gap to the paper (paper − baseline) says how far a factor would have to move the
result to close it; `closes` is the fraction of the N̄ gap a factor's difference covers.
"""
import math
from pathlib import Path

import numpy as np
import pandas as pd

import aggregatelib as agg
from mdlib import fmt, table

COLUMNS = ["d_um", "kind", "factor", "variant", "value", "n_seeds", "porosity",
           "porosity_difference", "porosity_se", "porosity_z", "coordination_mean",
           "coordination_difference", "coordination_se", "coordination_z",
           "paper_porosity_gap", "paper_coordination_gap", "closes_coordination_gap",
           "settled", "steps_mean", "note"]


def _z(diff, se):
    return diff / se if math.isfinite(diff) and math.isfinite(se) and se > 0 else math.nan


def _size_key(d):
    return f"{float(d):g}"


def physics_rows(tradeoff):
    """Rows of the physics factors from the trade-off table (compare_variants' CSV)."""
    rows = []
    for _, r in tradeoff.iterrows():
        if bool(r.get("default")) or r["status"] != "compared":
            continue
        n, n_ref = int(r["n_seeds"]), int(r["reference_n_seeds"])
        rows_q = {}
        for q, std in (("porosity", r["reference_porosity_std"]),
                       ("coordination", r["reference_coordination_std"])):
            diff = float(r[f"{q}_difference"])
            se = float(std) * math.sqrt(1.0 / n + 1.0 / n_ref) if n_ref >= 2 else math.nan
            rows_q[q] = (diff, se)
        rows.append({
            "d_um": float(r["d_um"]), "kind": "physics", "factor": r["knob"],
            "variant": r["variant"], "value": r["value"], "n_seeds": n,
            "porosity": r["porosity_mean"], "porosity_difference": rows_q["porosity"][0],
            "porosity_se": rows_q["porosity"][1],
            "porosity_z": _z(*rows_q["porosity"]),
            "coordination_mean": r["coordination_mean_mean"],
            "coordination_difference": rows_q["coordination"][0],
            "coordination_se": rows_q["coordination"][1],
            "coordination_z": _z(*rows_q["coordination"]),
            "settled": r["settled"], "steps_mean": r["steps_mean"], "note": r.get("note", ""),
        })
    return rows


def _paired(per_seed):
    """(mean difference, standard error) of per-seed differences."""
    d = np.asarray(per_seed, float)
    d = d[np.isfinite(d)]
    if len(d) == 0:
        return math.nan, math.nan
    se = float(np.std(d, ddof=1) / math.sqrt(len(d))) if len(d) > 1 else math.nan
    return float(np.mean(d)), se


def measurement_rows(analysis_dirs, base):
    """Rows of the measurement factors, from the baseline runs' analysis folders.
    `base`: the study's analysis settings (sample, margins, contact separation)."""
    per = {}  # (d_um, factor, value) -> list of (d_eps, d_N, eps, N)
    for adir in analysis_dirs:
        adir = Path(adir)
        d_um, _ = agg.run_of(adir)
        summary = pd.read_csv(adir / "summary.csv").iloc[0]
        eps0, n0 = float(summary["porosity"]), float(summary["coordination_mean"])
        cn = pd.read_csv(adir / "coordination.csv")
        for c, part in cn.groupby("c"):
            if math.isclose(c, base["contact_separation"]):
                continue
            mean = float((part["coordination"] * part["fraction"]).sum())
            per.setdefault((d_um, "contact criterion c", f"{c:g}"), []).append(
                (0.0, mean - n0, eps0, mean))
        samples = pd.read_csv(adir / "sample_sensitivity.csv")
        for _, s in samples.iterrows():
            same = (s["sample"] == base["sample"]
                    and math.isclose(s["floor_margin_d"], base["floor_margin_d"])
                    and math.isclose(s["surface_margin_d"], base["surface_margin_d"]))
            if same:
                continue
            name = "sample" if s["sample"] != base["sample"] else "slab margins"
            value = f"{s['sample']} {s['floor_margin_d']:g} d / {s['surface_margin_d']:g} d"
            per.setdefault((d_um, name, value), []).append(
                (s["porosity"] - eps0, s["coordination_mean"] - n0, s["porosity"],
                 s["coordination_mean"]))
    rows = []
    for (d_um, factor, value), vals in sorted(per.items()):
        de, se_e = _paired([v[0] for v in vals])
        dn, se_n = _paired([v[1] for v in vals])
        rows.append({
            "d_um": d_um, "kind": "measurement", "factor": factor,
            "variant": f"measure: {value}", "value": value, "n_seeds": len(vals),
            "porosity": float(np.mean([v[2] for v in vals])), "porosity_difference": de,
            "porosity_se": se_e, "porosity_z": _z(de, se_e),
            "coordination_mean": float(np.mean([v[3] for v in vals])),
            "coordination_difference": dn, "coordination_se": se_n,
            "coordination_z": _z(dn, se_n), "settled": True, "steps_mean": math.nan,
            "note": "the baseline's packings, measured another way (no new run)",
        })
    return rows


def sensitivity_table(tradeoff, analysis_dirs, base, reference):
    """The full table (COLUMNS), with the paper's gap at each size beside every factor.
    `reference`: Table II (d_um, porosity, coordination_mean)."""
    rows = physics_rows(tradeoff) + measurement_rows(analysis_dirs, base)
    out = pd.DataFrame(rows, columns=COLUMNS)
    baseline = tradeoff[tradeoff["default"].astype(bool)]
    baseline = baseline.set_index(baseline["d_um"].map(_size_key))
    ref = reference.set_index(reference["d_um"].map(_size_key))
    for i, r in out.iterrows():
        key = _size_key(r["d_um"])
        if key in ref.index and key in baseline.index:
            gap_e = float(ref.at[key, "porosity"]) - float(baseline.at[key, "porosity_mean"])
            gap_n = (float(ref.at[key, "coordination_mean"])
                     - float(baseline.at[key, "coordination_mean_mean"]))
            out.at[i, "paper_porosity_gap"] = gap_e
            out.at[i, "paper_coordination_gap"] = gap_n
            out.at[i, "closes_coordination_gap"] = (
                r["coordination_difference"] / gap_n if gap_n != 0 else math.nan)
    return out.sort_values(["d_um", "kind", "factor", "variant"]).reset_index(drop=True)


def baseline_rows(tradeoff, reference):
    """Per size: the baseline's seed mean ± std and the paper's value."""
    base = tradeoff[tradeoff["default"].astype(bool)]
    ref = reference.set_index(reference["d_um"].map(_size_key))
    rows = []
    for _, b in base.sort_values("d_um").iterrows():
        key = _size_key(b["d_um"])
        pe = ref.at[key, "porosity"] if key in ref.index else math.nan
        pn = ref.at[key, "coordination_mean"] if key in ref.index else math.nan
        rows.append([fmt(b["d_um"]), str(int(b["n_seeds"])),
                     f"{fmt(b['porosity_mean'], 4)} ± {fmt(b['porosity_std'], 4)}", fmt(pe),
                     f"{fmt(b['coordination_mean_mean'], 3)} ± {fmt(b['coordination_mean_std'], 3)}",
                     fmt(pn)])
    return table(["d (µm)", "seeds", "ε baseline", "ε paper", "N̄ baseline", "N̄ paper"], rows)


def largest(tab, d_um, n=5, quantity="coordination"):
    """The n factors with the largest |difference| of `quantity` at size d_um."""
    part = tab[np.isclose(tab["d_um"], d_um)].copy()
    part["_abs"] = part[f"{quantity}_difference"].abs()
    return part.sort_values("_abs", ascending=False).head(n)


def _row(r):
    return [r["kind"], str(r["factor"]), str(r["value"]),
            f"{fmt(r['coordination_difference'], 3)} ± {fmt(r['coordination_se'], 3)}",
            fmt(r["coordination_z"], 2),
            f"{fmt(r['porosity_difference'], 4)} ± {fmt(r['porosity_se'], 4)}",
            fmt(r["porosity_z"], 2), fmt(r["closes_coordination_gap"], 2)]


HEAD = ["kind", "factor", "value", "ΔN̄ ± se", "z(N̄)", "Δε ± se", "z(ε)", "share of N̄ gap"]


def to_markdown(tab, tradeoff, reference, n_top=5):
    """The sensitivity section: the baseline against the paper, the largest effects per
    size, then every factor."""
    text = ("Differences from the baseline (the study's reference variant); ± one standard "
            "error (physics: baseline seed std × sqrt(1/n + 1/n_baseline); measurement: "
            "paired over the baseline's seeds). z = difference / se; |z| > 2 is beyond the "
            "seed scatter. *Share of N̄ gap*: the factor's ΔN̄ over (paper − baseline); 1 "
            "would close it, a negative share widens it.\n\n")
    text += "Baseline against the paper:\n\n" + baseline_rows(tradeoff, reference) + "\n"
    for d in sorted(tab["d_um"].unique()):
        top = largest(tab, d, n_top)
        gap = top["paper_coordination_gap"].dropna()
        gap_text = f" (paper − baseline: ΔN̄ {fmt(gap.iloc[0], 2)})" if len(gap) else ""
        text += (f"\n**{fmt(d)} µm: the {n_top} largest effects on N̄**{gap_text}\n\n"
                 + table(HEAD, [_row(r) for _, r in top.iterrows()]) + "\n")
    text += "\n**Every factor**\n\n"
    rows = [[fmt(r["d_um"])] + _row(r) for _, r in tab.iterrows()]
    text += table(["d (µm)"] + HEAD, rows) + "\n"
    return text
