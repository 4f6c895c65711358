"""What the width of a size distribution does to a packing: porosity and N̄, overall and per
size class, at each width of a lognormal against the monosized packing (σ_g = 1) at the same
median size, with seed errors; and the particle-size distribution of the sample beside the
scene's.

Errors are standard errors of seed means (std/√n); a difference's error is both points' in
quadrature, z = difference / error. The tables are the study's aggregates
(aggregate_study.py): summary_by_size.csv, size_classes_by_size.csv and
size_distribution_by_size.csv, each one row a median size and width (and size class or
population); lengths of the size tables in the packing's own mean diameter (packstat)."""
import math

import numpy as np
import pandas as pd

from mdlib import few_seeds_note, fmt, table

SIZE = "d_um"                                      # the lognormal's median diameter
SEEDS = "n_seeds"
GEOMETRIC_STD = "particles.lognormal.geometric_std"
DISTRIBUTION = "particles.size_distribution"
MEASURES = (("porosity", "ε"), ("coordination_mean", "N̄"))
POPULATIONS = ("scene", "packing", "sample")
PSD_COLUMNS = (("d_min_d", "D_min"), ("d10_d", "d10"), ("d50_d", "d50"), ("d90_d", "d90"),
               ("d_max_d", "D_max"), ("sauter_mean_d", "Sauter mean"),
               ("geometric_std", "σ_g (exp std ln D)"))


def widths(agg):
    """σ_g of each row: the swept geometric std; 1 where the packing is monosized or the table
    has no such column."""
    if GEOMETRIC_STD not in agg:
        return pd.Series(1.0, index=agg.index)
    sigma = pd.to_numeric(agg[GEOMETRIC_STD], errors="coerce").fillna(1.0)
    if DISTRIBUTION in agg:
        sigma = sigma.where(agg[DISTRIBUTION].astype(str) != "monosized", 1.0)
    return sigma


def _se(row, measure):
    return float(row[f"{measure}_std"]) / math.sqrt(float(row[SEEDS])) \
        if f"{measure}_std" in row and row[SEEDS] > 0 else math.nan


def _monosized(agg, d_um):
    """The monosized row (σ_g = 1) at a median size, None where the study has none."""
    rows = agg[(agg[SIZE] == d_um) & np.isclose(widths(agg), 1.0)]
    return rows.iloc[0] if len(rows) else None


def _difference(value, err, ref_value, ref_err):
    diff = value - ref_value
    combined = math.hypot(err, ref_err)
    return diff, combined, diff / combined if combined > 0 else math.nan


def against_monosized(agg):
    """One row per median size and width: ε and N̄ with their standard errors and their
    differences from the monosized packing at that size (error, z)."""
    agg = agg.assign(_sigma=widths(agg))
    rows = []
    for _, r in agg.sort_values([SIZE, "_sigma"]).iterrows():
        mono = _monosized(agg, r[SIZE])
        out = {SIZE: r[SIZE], "geometric_std": r["_sigma"], SEEDS: r[SEEDS]}
        for m, _ in MEASURES:
            out[m], out[f"{m}_err"] = float(r[f"{m}_mean"]), _se(r, m)
            if mono is not None and not math.isclose(r["_sigma"], 1.0):
                out[f"{m}_diff"], out[f"{m}_diff_err"], out[f"{m}_z"] = _difference(
                    out[m], out[f"{m}_err"], float(mono[f"{m}_mean"]), _se(mono, m))
            else:
                out[f"{m}_diff"] = out[f"{m}_diff_err"] = out[f"{m}_z"] = math.nan
        rows.append(out)
    return pd.DataFrame(rows)


def classes_against_monosized(classes, agg):
    """One row per median size, width with more than one class, and class: its diameter range
    and mean, its sample count, N̄ ± error and the difference from the monosized packing's N̄."""
    if classes.empty:
        return pd.DataFrame()
    classes = classes.assign(_sigma=widths(classes))
    counts = classes.groupby([SIZE, "_sigma"])["class"].transform("nunique")
    rows = []
    for _, c in classes[counts > 1].sort_values([SIZE, "_sigma", "class"]).iterrows():
        mono = _monosized(agg, c[SIZE])
        value, err = float(c["coordination_mean_mean"]), _se(c, "coordination_mean")
        out = {SIZE: c[SIZE], "geometric_std": c["_sigma"], "class": int(c["class"]),
               "diameter_lo_d": c["diameter_lo_d_mean"], "diameter_hi_d": c["diameter_hi_d_mean"],
               "diameter_mean_d": c["diameter_mean_d_mean"], "n_sample": c["n_sample_mean"],
               "coordination_mean": value, "coordination_mean_err": err}
        if mono is not None:
            out["coordination_mean_diff"], out["coordination_mean_diff_err"], out["coordination_mean_z"] = \
                _difference(value, err, float(mono["coordination_mean_mean"]), _se(mono, "coordination_mean"))
        rows.append(out)
    return pd.DataFrame(rows)


def _z(row, m):
    return f"{fmt(row[f'{m}_diff'], 2, row[f'{m}_diff_err'])} ({fmt(row[f'{m}_z'], 2)} σ)" \
        if math.isfinite(row[f"{m}_diff"]) else "— (monosized)"


def overall_table(result):
    return table(["median d (µm)", "σ_g", "seeds", "ε ± err", "ε − monosized (z)", "N̄ ± err",
                  "N̄ − monosized (z)"],
                 [[fmt(r[SIZE]), fmt(r["geometric_std"]), int(r[SEEDS]),
                   fmt(r["porosity"], 3, r["porosity_err"]), _z(r, "porosity"),
                   fmt(r["coordination_mean"], 3, r["coordination_mean_err"]),
                   _z(r, "coordination_mean")] for _, r in result.iterrows()])


def class_table(per_class):
    return table(["median d (µm)", "σ_g", "class", "D range (packing mean)", "D mean",
                  "in the sample", "N̄ ± err", "N̄ − monosized (z)"],
                 [[fmt(r[SIZE]), fmt(r["geometric_std"]), int(r["class"]),
                   f"{fmt(r['diameter_lo_d'], 3)}–{fmt(r['diameter_hi_d'], 3)}",
                   fmt(r["diameter_mean_d"], 3), fmt(r["n_sample"], 3),
                   fmt(r["coordination_mean"], 3, r["coordination_mean_err"]),
                   _z(r, "coordination_mean") if "coordination_mean_diff" in r else "—"]
                  for _, r in per_class.iterrows()])


def psd_table(dist):
    """The size distributions of the scene (as asked), the packing and the sample, seed means."""
    if dist.empty:
        return "no size_distribution.csv in the runs\n"
    dist = dist.assign(_sigma=widths(dist),
                       _order=dist["population"].map({p: k for k, p in enumerate(POPULATIONS)}))
    return table(["median d (µm)", "σ_g", "population", *[label for _, label in PSD_COLUMNS]],
                 [[fmt(r[SIZE]), fmt(r["_sigma"]), r["population"],
                   *[fmt(r.get(f"{c}_mean"), 3) for c, _ in PSD_COLUMNS]]
                  for _, r in dist.sort_values([SIZE, "_sigma", "_order"]).iterrows()])


def statement(result, per_class):
    """Per median size: ε and N̄ at the widest width against the monosized packing; the
    smallest and largest class's N̄ there."""
    lines = []
    for d, part in result.groupby(SIZE, sort=True):
        wide = part.loc[part["geometric_std"].idxmax()]
        if math.isclose(wide["geometric_std"], 1.0) or not math.isfinite(wide["porosity_diff"]):
            lines.append(f"{fmt(d)} µm: no width beside the monosized packing to compare.")
            continue
        mono = part[np.isclose(part["geometric_std"], 1.0)].iloc[0]
        both = {m: f"{fmt(mono[m], 3, mono[f'{m}_err'])} → {fmt(wide[m], 3, wide[f'{m}_err'])}"
                for m, _ in MEASURES}
        text = (f"{fmt(d)} µm: from σ_g = 1 to {fmt(wide['geometric_std'])}, ε {both['porosity']} "
                f"(Δ = {_z(wide, 'porosity')}), N̄ {both['coordination_mean']} "
                f"(Δ = {_z(wide, 'coordination_mean')})")
        if not per_class.empty:
            here = per_class[(per_class[SIZE] == d)
                             & np.isclose(per_class["geometric_std"], wide["geometric_std"])]
            if len(here) > 1:
                lo, hi = here.loc[here["class"].idxmin()], here.loc[here["class"].idxmax()]
                text += (f"; at σ_g = {fmt(wide['geometric_std'])} the smallest class "
                         f"(D {fmt(lo['diameter_lo_d'], 3)}–{fmt(lo['diameter_hi_d'], 3)}) has N̄ = "
                         f"{fmt(lo['coordination_mean'], 3, lo['coordination_mean_err'])}, the largest "
                         f"(D {fmt(hi['diameter_lo_d'], 3)}–{fmt(hi['diameter_hi_d'], 3)}) "
                         f"{fmt(hi['coordination_mean'], 3, hi['coordination_mean_err'])}")
        lines.append(text + ".")
    lines += fine_against_coarse(result)
    return "".join(f"- {line}\n" for line in lines)


def fine_against_coarse(result):
    """Per width and measure, each finer size's change from its monosized packing minus the
    coarsest size's (error in quadrature, z): what the width does beyond what it does to a
    packing where van der Waals does not matter."""
    sizes = sorted(result[SIZE].unique())
    if len(sizes) < 2:
        return []
    coarse = result[result[SIZE] == sizes[-1]].set_index("geometric_std")
    lines = []
    for sigma in sorted(set(result["geometric_std"]) - {1.0}):
        if sigma not in coarse.index or not math.isfinite(coarse.loc[sigma, "porosity_diff"]):
            continue
        parts = []
        for d in sizes[:-1]:
            fine = result[(result[SIZE] == d) & np.isclose(result["geometric_std"], sigma)]
            if fine.empty:
                continue
            f, c = fine.iloc[0], coarse.loc[sigma]
            for m, symbol in MEASURES:
                diff, err, z = _difference(f[f"{m}_diff"], f[f"{m}_diff_err"], c[f"{m}_diff"],
                                           c[f"{m}_diff_err"])
                parts.append(f"{symbol} at {fmt(d)} µm {fmt(diff, 2, err)} ({fmt(z, 2)} σ)")
        if parts:
            lines.append(f"At σ_g = {fmt(sigma)}, the change from the monosized packing at a fine "
                         f"size minus that at {fmt(sizes[-1])} µm: " + "; ".join(parts) + ".")
    return lines


def report(agg, classes, dist):
    """The report section's Markdown."""
    result = against_monosized(agg)
    per_class = classes_against_monosized(classes, agg)
    seeds = sorted({int(n) for n in agg[SEEDS]})
    text = ("Each width σ_g of the lognormal against the monosized packing (σ_g = 1) at the same "
            "median size. Errors are standard errors of seed means (std/√n, n = "
            f"{', '.join(map(str, seeds))} seeds); a difference's error is both in quadrature, "
            "z = difference / error. Diameters of the size tables are in the packing's own mean "
            "diameter 2⟨r⟩ (packstat), which exceeds the median at σ_g > 1.")
    text += few_seeds_note(seeds) + "\n\n"
    text += statement(result, per_class) + "\nPorosity and mean coordination number per width:\n\n"
    text += overall_table(result)
    if not per_class.empty:
        text += ("\nN̄ per size class (packstat: quintiles by number over the packing, class 0 "
                 "the smallest; N̄ over each class's sample members, contacts with any class), "
                 "against the monosized packing's N̄:\n\n" + class_table(per_class))
    text += ("\nParticle-size distribution: the scene's as requested (the truncated "
             "distribution's bounds, median, Sauter mean and σ_g), the packing's and the "
             "sample's (nearest-rank quantiles), seed means:\n\n" + psd_table(dist))
    return text
