"""The reference check: a study's per-size means against the paper's numbers.

Each check of the study names a quantity (porosity, coordination_mean), what to compare with
(the paper's Table II value at the same size, or the coarse random-packing limits), the sizes,
and a tolerance with its source. A row passes when |mean - reference| <= tolerance
(for the coarse limits: when the mean lies within [dense - tol, loose + tol]).
A missing value is a failure, never a silent pass. A size the paper has no value for (e.g. 3
or 500 µm) is not a breach: its row says "no reference at this size" and does not fail the
check, unless the study asks for `reference.require_all` (then it is "FAIL (no reference)").

A check may list known disagreements (size, the value we measured, how far it may move, why):
such a row outside the paper's tolerance is reported as "known disagreement" and does not fail
the check, as long as our value stays within its own tolerance of the recorded one.
"""
import math

import pandas as pd

COLUMNS = ["quantity", "against", "d_um", "value", "seed_std", "n_seeds", "reference",
           "difference", "tolerance", "verdict", "tolerance_source"]


KNOWN = "known disagreement"
NO_REFERENCE = "no reference at this size"
# Verdicts that do not fail the check.
NOT_FAILING = ("pass", KNOWN, NO_REFERENCE)


def _size_key(d):
    return f"{float(d):g}"


def tolerance_for(spec, std, n):
    """abs, or max(abs, k s sqrt(1 + 1/n)) when a seed-spread factor k is given."""
    tol = float(spec["abs"])
    k = spec.get("seed_spread_factor")
    if k is not None and n and n > 1 and std is not None and math.isfinite(std):
        tol = max(tol, float(k) * float(std) * math.sqrt(1.0 + 1.0 / n))
    return tol


def compare(by_size, table2, coarse, checks, require_all=False):
    """Rows of the check table (a DataFrame with COLUMNS). Every size of the study gets a row
    per Table II check, so that a size without a reference is listed as such, not left out."""
    by_size = by_size.assign(_key=by_size["d_um"].map(_size_key)).set_index("_key")
    table2 = table2.assign(_key=table2["d_um"].map(_size_key)).set_index("_key")
    limits = dict(zip(coarse["name"], coarse["porosity"]))
    rows = []
    for check in checks:
        q = check["quantity"]
        against = check.get("against", "table2")
        if check.get("d_um"):
            sizes = [_size_key(d) for d in check["d_um"]]
        else:
            sizes = list(by_size.index)
        for key in sizes:
            have = key in by_size.index and f"{q}_mean" in by_size.columns
            value = float(by_size.at[key, f"{q}_mean"]) if have else math.nan
            std = float(by_size.at[key, f"{q}_std"]) if have and f"{q}_std" in by_size.columns else math.nan
            n = int(by_size.at[key, "n_seeds"]) if key in by_size.index else 0
            tol = tolerance_for(check["tolerance"], std, n)
            if against == "table2":
                ref = float(table2.at[key, q]) if key in table2.index else math.nan
                reference = ref
                diff = value - ref
                ok = abs(diff) <= tol
            else:
                lo, hi = float(limits["random_dense"]), float(limits["random_loose"])
                reference = f"{lo:g}–{hi:g}"
                diff = 0.0 if lo <= value <= hi else (value - lo if value < lo else value - hi)
                ok = lo - tol <= value <= hi + tol
            known = {_size_key(k["d_um"]): k for k in check.get("known_disagreements", [])}
            if not math.isfinite(value):
                verdict = "FAIL (no value)"
            elif against == "table2" and not math.isfinite(reference):
                verdict = "FAIL (no reference)" if require_all else NO_REFERENCE
            elif ok:
                verdict = "pass"
            elif key in known:
                k = known[key]
                moved = abs(value - float(k["measured"]))
                verdict = (KNOWN if moved <= float(k["tolerance"]) else
                           f"FAIL (moved {moved:.3g} from the recorded known disagreement {k['measured']:g})")
            else:
                verdict = "FAIL"
            rows.append({"quantity": q, "against": against, "d_um": float(key), "value": value,
                         "seed_std": std, "n_seeds": n, "reference": reference,
                         "difference": diff, "tolerance": tol, "verdict": verdict,
                         "tolerance_source": check["tolerance"]["source"] + (
                             f" Known disagreement at {known[key]['d_um']:g} µm (recorded "
                             f"{known[key]['measured']:g}, may move {known[key]['tolerance']:g}): "
                             f"{known[key]['reason']}" if verdict != "pass" and key in known else "")})
    return pd.DataFrame(rows, columns=COLUMNS)


def settled_rows(runs):
    """One row per run that did not come to rest: its numbers are not a packing at rest."""
    rows = []
    for _, r in runs.iterrows():
        reason = r.get("prov_stop_reason")
        if reason != "settled":
            rows.append({"quantity": f"stop reason (seed {int(r['seed'])})", "against": "settled",
                         "d_um": float(r["d_um"]), "value": str(reason), "seed_std": math.nan,
                         "n_seeds": 1, "reference": "settled", "difference": math.nan,
                         "tolerance": math.nan, "verdict": "FAIL",
                         "tolerance_source": "reference.require_settled: a run must end at rest "
                                             "(packsim provenance stop_reason)"})
    return pd.DataFrame(rows, columns=COLUMNS)


def passed(table):
    """At least one row, and none that fails (an empty check has checked nothing)."""
    return bool(len(table)) and bool(table["verdict"].isin(NOT_FAILING).all())


def no_reference_lines(table):
    """One line per size the paper has no value for: '3 µm: no reference at this size (...)'."""
    rows = table[table["verdict"] == NO_REFERENCE]
    lines = []
    for d, group in rows.groupby("d_um", sort=True):
        lines.append(f"{_fmt(float(d))} µm: {NO_REFERENCE} ({', '.join(dict.fromkeys(group['quantity']))})")
    return lines


def failure_reason(table):
    """Why the check failed, in words (None when it passed)."""
    if passed(table):
        return None
    if not len(table):
        return "Nothing was checked: the study's reference.checks is empty."
    verdicts = table["verdict"][~table["verdict"].isin(NOT_FAILING)]
    if verdicts.eq("FAIL (no reference)").all():
        return ("reference.require_all is set and the paper has no value at some sizes of the "
                "study.")
    return ("A value is outside its tolerance. Do not widen the tolerance to pass: find out why "
            "(see the report), or record the disagreement.")


def _fmt(v, digits=4):
    if isinstance(v, str):
        try:
            v = float(v)
        except ValueError:
            return v
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def to_markdown(table):
    """The check table as Markdown (sources as numbered notes below it)."""
    sources = list(dict.fromkeys(table["tolerance_source"]))
    head = ["quantity", "d (µm)", "value", "seed std", "seeds", "reference", "difference",
            "tolerance", "verdict", "source"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        suffix = {"table2": "", "coarse_limits": " (coarse limits)"}.get(r["against"], "")
        cells = [r["quantity"] + suffix,
                 _fmt(r["d_um"]), _fmt(r["value"]), _fmt(r["seed_std"], 2), str(r["n_seeds"]),
                 _fmt(r["reference"]), _fmt(r["difference"], 3), _fmt(r["tolerance"], 3),
                 r["verdict"], f"[{sources.index(r['tolerance_source']) + 1}]"]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    for i, s in enumerate(sources, 1):
        lines.append(f"[{i}] {s}  ")
    return "\n".join(lines) + "\n"


def statement(table):
    """A plain sentence or two: where we agree with the paper and where we do not."""
    if table.empty:
        return "No quantity was checked against the paper.\n"
    def item(r):
        what = str(r["quantity"]).replace("_", " ")
        ref = r["reference"] if isinstance(r["reference"], str) else _fmt(r["reference"])
        if r["against"] == "settled":
            return f"{what} at {_fmt(r['d_um'])} µm is {r['value']}, not settled"
        return f"{what} at {_fmt(r['d_um'])} µm ({_fmt(r['value'])} against {ref}, tolerance {_fmt(r['tolerance'], 3)})"
    no_ref = table[table["verdict"] == NO_REFERENCE]
    table = table[table["verdict"] != NO_REFERENCE]
    good = [item(r) for _, r in table.iterrows() if r["verdict"] == "pass"]
    bad = [item(r) + f": {r['verdict']}" for _, r in table.iterrows() if r["verdict"] != "pass"]
    n_known = int((table["verdict"] == KNOWN).sum())
    out = []
    if len(no_ref):
        sizes = ", ".join(_fmt(d) for d in dict.fromkeys(no_ref["d_um"]))
        out.append(f"The paper gives no value at {sizes} µm, so nothing is checked there.")
    if bad:
        known_note = (f" ({n_known} of them recorded as known disagreements, see the check's sources)"
                      if n_known else "")
        out.append(f"The study DISAGREES with the paper on {len(bad)} of {len(table)} checked values"
                   + known_note + ": " + "; ".join(bad) + ".")
    if good:
        out.append(f"{'It' if bad else 'The study'} agrees within tolerance on {len(good)} of {len(table)}: " + "; ".join(good) + ".")
    return " ".join(out) + "\n"
