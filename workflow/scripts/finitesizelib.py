"""Is a packing converged in the number of particles N? Porosity and N̄ at each N of a study
sweeping the box width and the particle count, against the smallest N at the same size (the
scene's N = 1024 of Table II in studies/finite_size.yaml), with seed errors, a verdict against
the accuracy bound, and each run's wall time.

Two routes from the smallest N: the width route keeps the column height (N / width² fixed, a
wider box), the height route keeps the width (a taller column, a deeper bed). Errors are
standard errors of seed means (std/√n). A point of one seed has no seed spread: its error is
the smallest N's seed std scaled by √(N_ref/N), the 1/√N of a mean over N particles, and is
marked as such. A difference's error is both points' in quadrature, z = difference / error.

The verdict holds each difference Δ, with K standard errors either side, against the bound
(|Δε| ≤ 0.01, |ΔN̄| ≤ 0.1, the accuracy bound of the time-step trade-off): converged within the
bound where both intervals lie inside it, moves beyond the bound where either lies outside,
unresolved where an interval straddles it (the error is too large to tell).

The input is the study's runs.csv (aggregatelib.run_table: one row per run, a column per
swept key, packstat's summary, packsim's provenance); `scene` gives, per size, the scene's
values of the keys a study does not sweep and its initial porosity ε₀."""
import math

import numpy as np
import pandas as pd

from mdlib import few_seeds_note, fmt, table

SIZE = "d_um"
WIDTH = "box.width_diameters"                     # L / d
COUNT = "particles.count"                         # N
INITIAL_POROSITY = "initial.porosity"             # ε₀ of the random loose column
MEASURES = (("porosity", "ε", 0.01), ("coordination_mean", "N̄", 0.1))   # (column, symbol, bound)
K = 2                                             # standard errors either side of a difference
WALL, STEPS = "prov_wall_time_s", "prov_steps"
CONVERGED, BEYOND, UNRESOLVED = ("converged within the bound", "moves beyond the bound",
                                 "unresolved (error too large to tell)")
SEEDS_ERROR, SCALED_ERROR = "seeds", "scaled"     # where a point's error comes from


def column_height_d(count, width_d, initial_porosity):
    """The initial column's height in d: N (π/6) d³ / ((1 − ε₀) L²)."""
    return count * (math.pi / 6) / ((1 - initial_porosity) * width_d ** 2)


def _scene(scene, d_um):
    for key, values in scene.items():
        if math.isclose(float(key), float(d_um), rel_tol=1e-9):
            return values
    return {}


def _route(width, count, ref_width, ref_count):
    if math.isclose(width, ref_width) and count == ref_count:
        return "reference"
    if math.isclose(width, ref_width):
        return "height"
    if math.isclose(count / width ** 2, ref_count / ref_width ** 2):
        return "width"
    return "width and height"


def points(runs, scene):
    """One row per size and (width, N): seeds, ε and N̄ mean and seed std, the column's
    initial and the bed's height (packstat's surface, d), sample size and wall time per run."""
    runs = runs.copy()
    for key in (WIDTH, COUNT):
        if key not in runs:
            runs[key] = [_scene(scene, d).get(key) for d in runs[SIZE]]
    runs[COUNT] = runs[COUNT].astype(int)
    runs[WIDTH] = runs[WIDTH].astype(float)
    rows = []
    for (d, width, count), g in runs.groupby([SIZE, WIDTH, COUNT], sort=True):
        eps0 = float(_scene(scene, d).get(INITIAL_POROSITY, math.nan))
        row = {SIZE: d, "box_width_d": width, "n_particles": count, "n_seeds": len(g),
               "column_height_d": column_height_d(count, width, eps0),
               "bed_height_d": g["surface_z_d"].mean() if "surface_z_d" in g else math.nan,
               "n_sample": g["n_sample"].mean() if "n_sample" in g else math.nan,
               "wall_time_s": g[WALL].mean() if WALL in g else math.nan,
               "steps": g[STEPS].mean() if STEPS in g else math.nan}
        for m, _, _ in MEASURES:
            row[m] = g[m].mean()
            row[f"{m}_std"] = g[m].std(ddof=1) if len(g) > 1 else math.nan
        rows.append(row)
    return pd.DataFrame(rows)


def _with_errors(part, ref):
    """Each point's standard error and its source: std/√n from its seeds, or (one seed) the
    reference's seed std scaled by √(N_ref/N); NaN where neither exists."""
    for m, _, _ in MEASURES:
        seeds = part[f"{m}_std"] / np.sqrt(part["n_seeds"])
        scaled = ref[f"{m}_std"] * np.sqrt(ref["n_particles"] / part["n_particles"])
        one = part["n_seeds"] < 2
        part[f"{m}_err"] = np.where(one, scaled, seeds)
        part[f"{m}_err_source"] = np.where(one, np.where(np.isfinite(scaled), SCALED_ERROR, "none"),
                                           SEEDS_ERROR)
    return part


def measure_verdict(diff, err, bound):
    """One difference against its bound, K errors either side (module docstring)."""
    if not (math.isfinite(diff) and math.isfinite(err)):
        return UNRESOLVED
    if abs(diff) + K * err <= bound:
        return CONVERGED
    if abs(diff) - K * err > bound:
        return BEYOND
    return UNRESOLVED


def combine(verdicts):
    """Several verdicts as one: beyond if any is, converged if all are, else unresolved."""
    verdicts = list(verdicts)
    if any(v == BEYOND for v in verdicts):
        return BEYOND
    if verdicts and all(v == CONVERGED for v in verdicts):
        return CONVERGED
    return UNRESOLVED


def difference(a, b):
    """Point a minus point b: {m_diff, m_diff_err, m_z, m_verdict} and the joint verdict."""
    out, verdicts = {}, []
    for m, _, bound in MEASURES:
        diff = float(a[m] - b[m])
        err = math.hypot(float(a[f"{m}_err"]), float(b[f"{m}_err"]))
        out[f"{m}_diff"], out[f"{m}_diff_err"] = diff, err
        out[f"{m}_z"] = diff / err if err > 0 else math.nan
        out[f"{m}_verdict"] = measure_verdict(diff, err, bound)
        verdicts.append(out[f"{m}_verdict"])
    out["verdict"] = combine(verdicts)
    return out


def compare(runs, scene):
    """One row per size and point: `points` with errors, its route from the smallest N at
    that size (the reference), its difference from the reference and the cost ratios."""
    pts = points(runs, scene)
    parts = []
    for d, part in pts.groupby(SIZE, sort=True):
        part = part.sort_values(["n_particles", "box_width_d"]).reset_index(drop=True)
        ref = part.iloc[0]
        part = _with_errors(part, ref)
        ref = part.iloc[0]
        part["route"] = [_route(w, n, ref["box_width_d"], ref["n_particles"])
                         for w, n in zip(part["box_width_d"], part["n_particles"])]
        diffs = [difference(r, ref) if r["route"] != "reference" else {} for _, r in part.iterrows()]
        part = pd.concat([part, pd.DataFrame(diffs, index=part.index)], axis=1)
        part["wall_time_ratio"] = part["wall_time_s"] / ref["wall_time_s"]
        part["steps_ratio"] = part["steps"] / ref["steps"]
        parts.append(part)
    out = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()
    for m, _, _ in MEASURES:
        for c in ("diff", "diff_err", "z", "verdict"):
            if f"{m}_{c}" not in out:
                out[f"{m}_{c}"] = math.nan
    if "verdict" not in out:
        out["verdict"] = math.nan
    return out


def route_summary(result):
    """Per size and route (width, height; a mixed point stands alone): the verdict for the
    reference N, and the converged answer's N: the smallest N of the route (the reference
    included) every larger N of which lies within the bound of it; None where no N is shown
    converged. With its wall time per run and the ratio to the reference's."""
    rows = []
    for d, part in result.groupby(SIZE, sort=True):
        ref = part[part["route"] == "reference"].iloc[0]
        for route in [r for r in dict.fromkeys(part["route"]) if r != "reference"]:
            line = pd.concat([part[part["route"] == "reference"], part[part["route"] == route]])
            line = line.sort_values("n_particles").reset_index(drop=True)
            converged_at = None
            for i in range(len(line) - 1):
                if all(difference(line.iloc[j], line.iloc[i])["verdict"] == CONVERGED
                       for j in range(i + 1, len(line))):
                    converged_at = line.iloc[i]
                    break
            top = line.iloc[-1]
            rows.append({SIZE: d, "route": route, "n_max": int(top["n_particles"]),
                         "verdict": combine(line["verdict"].iloc[1:]),
                         "converged_n": int(converged_at["n_particles"]) if converged_at is not None else None,
                         "converged_wall_time_s": converged_at["wall_time_s"] if converged_at is not None else math.nan,
                         "converged_wall_time_ratio": (converged_at["wall_time_s"] / ref["wall_time_s"])
                         if converged_at is not None else math.nan,
                         "n_max_wall_time_s": top["wall_time_s"],
                         "n_max_wall_time_ratio": top["wall_time_s"] / ref["wall_time_s"]})
    return pd.DataFrame(rows)


def size_verdict(summary, d_um):
    return combine(summary[summary[SIZE] == d_um]["verdict"])


def _diff_text(r, m, symbol):
    return f"Δ{symbol} = {fmt(r[f'{m}_diff'], 2, r[f'{m}_diff_err'])} ({fmt(r[f'{m}_z'], 2)} σ)"


def _err_text(r, m):
    text = fmt(r[m], 4, r[f"{m}_err"])
    return text + " *" if r[f"{m}_err_source"] == SCALED_ERROR else text


def points_table(result):
    header = ["d (µm)", "route", "N", "width (d)", "column (d)", "bed (d)", "in the sample",
              "seeds", "ε ± err", "N̄ ± err", "Δε (z)", "ΔN̄ (z)", "verdict",
              "wall time a run (s)", "× ref"]
    rows = []
    for _, r in result.iterrows():
        ref = r["route"] == "reference"
        rows.append([fmt(r[SIZE]), r["route"], int(r["n_particles"]), fmt(r["box_width_d"]),
                     fmt(r["column_height_d"], 3), fmt(r["bed_height_d"], 3), fmt(r["n_sample"], 4),
                     int(r["n_seeds"]), _err_text(r, "porosity"), _err_text(r, "coordination_mean"),
                     "—" if ref else f"{fmt(r['porosity_diff'], 2, r['porosity_diff_err'])} ({fmt(r['porosity_z'], 2)})",
                     "—" if ref else f"{fmt(r['coordination_mean_diff'], 2, r['coordination_mean_diff_err'])} "
                                     f"({fmt(r['coordination_mean_z'], 2)})",
                     "—" if ref else r["verdict"], fmt(r["wall_time_s"], 3), fmt(r["wall_time_ratio"], 3)])
    return table(header, rows)


def _cost_text(part, s, n_ref):
    """What the converged answer of one route costs: its N's wall time a run and the ratio."""
    n = s["converged_n"]
    if n is None or n != n:
        return (f"not shown converged up to N = {s['n_max']}, so a converged answer there costs more "
                f"than {fmt(s['n_max_wall_time_s'], 3)} s a run ({fmt(s['n_max_wall_time_ratio'], 3)} × "
                f"the N = {n_ref} run)")
    if int(n) == n_ref:
        return f"converged at N = {n_ref} already"
    return (f"converged from N = {int(n)} on, {fmt(s['converged_wall_time_s'], 3)} s a run "
            f"({fmt(s['converged_wall_time_ratio'], 3)} × the N = {n_ref} run)")


def statement(result, summary):
    """Per size: is the reference N converged, along each route up to which N, and what the
    converged answer costs."""
    lines = []
    for d, part in result.groupby(SIZE, sort=True):
        ref = part[part["route"] == "reference"].iloc[0]
        here = summary[summary[SIZE] == d]
        n_ref = int(ref["n_particles"])
        if here.empty:
            lines.append(f"{fmt(d)} µm: only N = {n_ref} was run; nothing to compare.")
            continue
        routes = []
        for _, s in here.iterrows():
            top = part[(part["route"] == s["route"]) & (part["n_particles"] == s["n_max"])].iloc[0]
            routes.append(f"{s['route']} route to N = {s['n_max']}: {top['verdict']}; "
                          f"{_diff_text(top, 'porosity', 'ε')}, {_diff_text(top, 'coordination_mean', 'N̄')}; "
                          + _cost_text(part, s, n_ref))
        verdict = size_verdict(summary, d)
        text = f"{fmt(d)} µm, N = {n_ref} against larger N: **{verdict}**. " + ". ".join(
            r[0].upper() + r[1:] for r in routes) + ". "
        if verdict == CONVERGED:
            text += (f"The converged answer costs the N = {n_ref} run: {fmt(ref['wall_time_s'], 3)} s "
                     "of wall time a run.")
        lines.append(text.rstrip())
    return "".join(f"- {line}\n" for line in lines)


def report(result):
    """The report section's Markdown."""
    if result.empty:
        return "No runs.\n"
    summary = route_summary(result)
    seeds = sorted({int(n) for n in result["n_seeds"]})
    text = ("Porosity ε and mean coordination number N̄ at each particle count N against the "
            "smallest N at the same size (the reference), by the width route (a wider box, the "
            "column height fixed) and the height route (the same width, a taller column and a "
            "deeper bed). Errors are standard errors of seed means (std/√n, n = "
            f"{', '.join(map(str, seeds))} seeds); a point of one seed (marked *) has no seed "
            "spread, and its error is the reference's seed std scaled by √(N_ref/N), an "
            "estimate from the 1/√N of a mean over N particles. A difference's error is both "
            "points' in quadrature, z = difference / error. Verdict: the difference with "
            f"{K} errors either side against the bound |Δε| ≤ {MEASURES[0][2]:g}, "
            f"|ΔN̄| ≤ {MEASURES[1][2]:g}: {CONVERGED} where both lie inside it, {BEYOND} where "
            f"either lies outside, {UNRESOLVED} where one straddles it. The column is the "
            "initial column's height N (π/6) d³ / ((1 − ε₀) L²), the bed packstat's surface; "
            "wall time is the mean over a point's runs (packsim's provenance), × ref its ratio "
            "to the reference's.")
    text += few_seeds_note(seeds) + "\n\n"
    text += statement(result, summary) + "\nEach point:\n\n" + points_table(result)
    return text
