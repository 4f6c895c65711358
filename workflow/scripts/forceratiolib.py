"""Whether porosity and N̄ are functions of the van der Waals / weight force ratio alone: the
points a study reaches at a fixed size by a swept Hamaker constant or density, against the
size route (the sizes at the scene's own material) at the same force ratio.

The size route is interpolated in log χ (interpolate: a monotone cubic, with the seed
standard errors (std/√n) of its neighbouring sizes and an interpolation error). A point's
difference from it is compared with the combined error: the point's seed standard error, the
size route's and the interpolation's, in quadrature. The force ratio's own seed spread is not
in that error: the verdict is on the measures at the measured ratio."""
import math

import numpy as np
import pandas as pd
from scipy.interpolate import CubicSpline, PchipInterpolator

import fitlib
from mdlib import few_seeds_note, fmt, table

SIZE = "d_um"
SEEDS = "n_seeds"
MEASURES = (("porosity", "ε"), ("coordination_mean", "N̄"))
RATIOS = (("chi_v", "χ_v (Eq. 11)"), ("chi_v_prime", "χ'_v (Eq. 12)"))
# The swept keys a route moves at a fixed size (legend name, unit); a row whose keys all
# have the scene's values at its size lies on the size route.
ROUTE_KEYS = {"material.hamaker_j": ("Hamaker constant", "J"),
              "material.density_kg_m3": ("density", "kg/m³")}
SIZE_ROUTE = "size"
ON, MARGINAL = 2.0, 3.0  # bounds of |difference| / combined standard error: on the curve, marginal
OFF = "off"             # the verdict beyond MARGINAL


def _close(a, b):
    return b is not None and math.isclose(float(a), float(b), rel_tol=1e-9)


def routes(agg, scene_values):
    """The route of each row: the names of the route keys it holds away from the scene's
    values at its size ("Hamaker constant", "density", both), or SIZE_ROUTE.
    scene_values: {size as studylib.format_size spells it: {key: value}}."""
    from studylib import format_size
    names = []
    for _, row in agg.iterrows():
        at = scene_values.get(format_size(row[SIZE]), {})
        moved = [ROUTE_KEYS[k][0] for k in ROUTE_KEYS if k in agg and not _close(row[k], at.get(k))]
        names.append(" and ".join(moved) if moved else SIZE_ROUTE)
    return pd.Series(names, index=agg.index)


def standard_error(agg, column):
    """std/√n of a per-point seed mean (NaN with one seed)."""
    return agg[f"{column}_std"] / np.sqrt(agg[SEEDS])


def interpolate(log_x, values, errors, at):
    """(value, seed standard error, interpolation error) of the size route at log χ = at, NaN
    outside its range. The value: a monotone cubic (PCHIP) through the sizes in log χ, which
    neither overshoots between noisy points nor bends a straight stretch; its seed error: the
    two neighbouring sizes' errors weighted as linear interpolation weights them; the
    interpolation error: |PCHIP − cubic spline|, how much two reasonable curves through the
    same sizes disagree there (0 with fewer than three sizes: linear)."""
    order = np.argsort(log_x)
    log_x, values, errors = (np.asarray(a, float)[order] for a in (log_x, values, errors))
    if len(log_x) < 2 or not log_x[0] <= at <= log_x[-1]:
        return math.nan, math.nan, math.nan
    k = min(int(np.searchsorted(log_x, at, side="right")) - 1, len(log_x) - 2)
    t = (at - log_x[k]) / (log_x[k + 1] - log_x[k])
    seed_err = math.hypot((1 - t) * errors[k], t * errors[k + 1])
    if len(log_x) < 3:
        return (1 - t) * values[k] + t * values[k + 1], seed_err, 0.0
    value = float(PchipInterpolator(log_x, values)(at))
    return value, seed_err, abs(value - float(CubicSpline(log_x, values)(at)))


def verdict(z):
    if not math.isfinite(z):
        return "no seed error"
    if abs(z) <= ON:
        return "on the curve"
    return "marginal" if abs(z) <= MARGINAL else OFF


def paper_curve(paper, quantity):
    """The paper's Eq. 13 row for a ratio: the one with β < 0 (porosity rising with χ, as
    Fig. 12 shows; for χ'_v the sign-repaired reading), else the first."""
    rows = paper[paper["quantity"] == quantity]
    negative = rows[rows["beta"] < 0]
    return (negative if len(negative) else rows).iloc[0] if len(rows) else None


def compare(agg, scene_values, statistic, paper):
    """One row per point off the size route and per force ratio: the point's measures with
    their standard errors, the size route's at the same ratio, the differences, their
    z = difference / combined standard error and verdicts, and the paper's Eq. 13."""
    agg = agg.assign(_route=routes(agg, scene_values))
    rows = []
    for quantity, _ in RATIOS:
        col = f"{quantity}_{statistic}_mean"
        if col not in agg:
            continue
        ok = agg[np.isfinite(agg[col]) & (agg[col] > 0)]
        size = ok[ok["_route"] == SIZE_ROUTE]
        ref = paper_curve(paper, quantity)
        for _, r in ok[ok["_route"] != SIZE_ROUTE].iterrows():
            chi = float(r[col])
            out = {"ratio": quantity, "route": r["_route"], SIZE: r[SIZE], SEEDS: r[SEEDS],
                   **{k: r[k] for k in ROUTE_KEYS if k in agg}, "chi": chi,
                   "chi_std": r.get(f"{quantity}_{statistic}_std", math.nan),
                   "eq13_porosity": (float(fitlib.eq13(chi, ref["eps0"], ref["alpha"], ref["beta"]))
                                     if ref is not None else math.nan)}
            for m, _ in MEASURES:
                if f"{m}_mean" not in agg:
                    continue
                se = standard_error(size, m)
                on_size, on_size_err, interp_err = interpolate(
                    np.log10(size[col]), size[f"{m}_mean"], se, math.log10(chi))
                point_err = float(r[f"{m}_std"] / math.sqrt(r[SEEDS]))
                diff = float(r[f"{m}_mean"]) - on_size
                err = math.sqrt(point_err ** 2 + on_size_err ** 2 + interp_err ** 2)
                z = diff / err if err > 0 else math.nan
                out.update({m: float(r[f"{m}_mean"]), f"{m}_err": point_err,
                            f"{m}_size_route": on_size, f"{m}_size_route_err": on_size_err,
                            f"{m}_interpolation_err": interp_err,
                            f"{m}_diff": diff, f"{m}_diff_err": err, f"{m}_z": z,
                            f"{m}_verdict": ("outside the size route" if not math.isfinite(on_size)
                                             else verdict(z))})
            rows.append(out)
    return pd.DataFrame(rows)


def key_value(row, scene_values):
    """The route key's value at a point, with its factor of the scene's value."""
    from studylib import format_size
    at = scene_values.get(format_size(row[SIZE]), {})
    parts = []
    for k, (name, unit) in ROUTE_KEYS.items():
        if k in row and not _close(row[k], at.get(k)):
            factor = f" (× {float(row[k]) / float(at[k]):.3g})" if at.get(k) else ""
            parts.append(f"{name} {float(row[k]):.3g} {unit}{factor}")
    return "; ".join(parts)


def _both(m, r):
    return f"{fmt(r[f'{m}_diff'], 2, r[f'{m}_diff_err'])} ({fmt(r[f'{m}_z'], 2)} σ)"


def markdown_table(result, quantity, scene_values):
    part = result[result["ratio"] == quantity].sort_values(["route", SIZE, "chi"])
    rows = [[r["route"], fmt(r[SIZE]), key_value(r, scene_values), fmt(r["chi"], 3),
             fmt(r["porosity"], 3, r["porosity_err"]),
             fmt(r.get("coordination_mean"), 3, r.get("coordination_mean_err")),
             fmt(r["porosity_size_route"], 3, r["porosity_size_route_err"]), _both("porosity", r),
             fmt(r.get("coordination_mean_size_route"), 3, r.get("coordination_mean_size_route_err")),
             _both("coordination_mean", r), fmt(r["eq13_porosity"], 3),
             f"ε: {r['porosity_verdict']}; N̄: {r['coordination_mean_verdict']}"]
            for _, r in part.iterrows()]
    return table(["route", "d (µm)", "key value", "force ratio", "ε ± err", "N̄ ± err",
                  "size route ε at the ratio", "ε difference (z)", "size route N̄ at the ratio",
                  "N̄ difference (z)", "paper's Eq. 13 ε", "verdict"], rows)


def statement(result, quantity, label):
    """What the table says for one ratio, in numbers."""
    part = result[result["ratio"] == quantity]
    if part.empty:
        return f"With {label}: no point off the size route has this ratio.\n"
    lines = []
    for m, symbol in MEASURES:
        if f"{m}_verdict" not in part:
            continue
        inside = part[part[f"{m}_verdict"] != "outside the size route"]
        off = inside[inside[f"{m}_verdict"] == OFF]
        marginal = inside[inside[f"{m}_verdict"] == "marginal"]
        unknown = inside[inside[f"{m}_verdict"] == "no seed error"]
        text = (f"{symbol}: of {len(part)} points off the size route, {len(inside)} lie within its "
                f"range of {label}; {len(inside) - len(off) - len(marginal) - len(unknown)} within "
                f"{ON:g} combined standard errors of it, {len(marginal)} between {ON:g} and "
                f"{MARGINAL:g}, {len(off)} beyond {MARGINAL:g}")
        if len(unknown):
            text += f", {len(unknown)} without a seed error (one seed)"
        if len(inside) and inside[f"{m}_z"].notna().any():
            worst = inside.loc[inside[f"{m}_z"].abs().idxmax()]
            text += (f"; the largest, {fmt(worst[f'{m}_diff'], 2, worst[f'{m}_diff_err'])} "
                     f"({fmt(worst[f'{m}_z'], 2)} σ), by the {worst['route']} at {fmt(worst[SIZE])} µm")
        if len(off):
            where = ", ".join(f"{r['route']} at {fmt(r[SIZE])} µm, χ = {fmt(r['chi'], 3)} "
                              f"(Δ = {fmt(r[f'{m}_diff'], 2)})" for _, r in off.sort_values("chi").iterrows())
            text += f". Size matters beyond the force ratio at: {where}"
        lines.append(text + ".")
    words = {"collapse": f"collapse (every point within the size route's range within {ON:g} "
                         f"combined standard errors)",
             "marginal": f"collapse within {MARGINAL:g} combined standard errors (some points "
                         f"between {ON:g} and {MARGINAL:g})",
             "no collapse": f"no collapse (size matters beyond the force ratio: points beyond "
                            f"{MARGINAL:g} combined standard errors)",
             "undecided": "undecided (no point with a seed error within the size route's range)"}
    lines.append(f"Verdict ({label}): " + "; ".join(
        f"{dict(MEASURES)[m]}: {words[v]}" for m, v in verdicts(result, quantity).items()) + ".")
    return "\n".join(f"- {line}" for line in lines) + "\n"


def verdicts(result, quantity):
    """{measure: the overall verdict word} for one ratio (tests, the statement's last line)."""
    part = result[result["ratio"] == quantity]
    return {m: ("no collapse" if (part[f"{m}_verdict"] == OFF).any() else
                "marginal" if (part[f"{m}_verdict"] == "marginal").any() else
                "collapse" if (part[f"{m}_verdict"] == "on the curve").any() else "undecided")
            for m, _ in MEASURES if f"{m}_verdict" in part}


def report(result, scene_values, statistic, n_seeds):
    """The report section's Markdown: per ratio, the statement and the table."""
    seeds = sorted({int(n) for n in n_seeds})
    text = (f"Each point reached at a fixed size by a swept Hamaker constant or density is compared "
            f"with the size route (the sizes at the scene's own material) at the same force ratio "
            f"({statistic} over the sample), interpolated in log χ through the sizes by a "
            f"monotone cubic (PCHIP). Errors are standard errors of seed means (std/√n, n = "
            f"{', '.join(map(str, seeds))} seeds); a difference's error combines the point's, the "
            f"size route's (its neighbouring sizes') and the interpolation's (|PCHIP − cubic "
            f"spline| at that ratio) in quadrature, z = difference / error. Verdict per point: on "
            f"the curve |z| ≤ {ON:g}, marginal ≤ {MARGINAL:g}, off beyond; points outside the size "
            f"route's range of ratios get none. The ratio's own seed spread is not in the error. "
            f"The paper's Eq. 13 (β < 0) at each point's ratio is listed beside it.")
    text += few_seeds_note(seeds) + "\n"
    for quantity, label in RATIOS:
        text += f"\n### Against {label}\n\n" + statement(result, quantity, label) + "\n"
        if (result.get("ratio", pd.Series(dtype=str)) == quantity).any():
            text += markdown_table(result, quantity, scene_values)
    return text
