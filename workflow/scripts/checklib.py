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
           "difference", "tolerance", "verdict", "tolerance_source",
           "tolerance_with_reference", "verdict_with_reference"]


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


def tolerance_with_reference(spec, std, n):
    """The tolerance with the reference's own scatter σ_ref (tolerance.reference_std) added in
    quadrature to ours: max(abs, k sqrt(s²(1 + 1/n) + σ_ref²)); NaN without a σ_ref."""
    ref = spec.get("reference_std")
    if not ref:
        return math.nan
    k = float(spec.get("seed_spread_factor") or 1.0)
    ours = float(std) ** 2 * (1.0 + 1.0 / n) if n and n > 1 and math.isfinite(std) else 0.0
    return max(float(spec["abs"]), k * math.sqrt(ours + float(ref["value"]) ** 2))


def compare(by_size, table2, coarse, checks, require_all=False, seeds=None):
    """Rows of the check table (a DataFrame with COLUMNS). Every size of the study gets a row
    per Table II check, so that a size without a reference is listed as such, not left out.
    `seeds` ({size: number of seeds the study runs there}) names the study's sizes: a size
    missing from by_size, or with fewer seeds, fails as a missing run."""
    expected = {_size_key(d): int(n) for d, n in (seeds or {}).items()}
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
            sizes = list(by_size.index) + [k for k in expected if k not in by_size.index]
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
            elif key in expected and n < expected[key]:
                verdict = f"FAIL (missing runs: {n} of {expected[key]} seeds)"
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
            tol_ref = tolerance_with_reference(check["tolerance"], std, n)
            verdict_ref = ""
            if math.isfinite(tol_ref) and against == "table2" and math.isfinite(reference) \
                    and math.isfinite(value):
                verdict_ref = "pass" if abs(diff) <= tol_ref else "outside"
            rows.append({"tolerance_with_reference": tol_ref, "verdict_with_reference": verdict_ref,
                         "quantity": q, "against": against, "d_um": float(key), "value": value,
                         "seed_std": std, "n_seeds": n, "reference": reference,
                         "difference": diff, "tolerance": tol, "verdict": verdict,
                         "tolerance_source": sentences(
                             check["tolerance"]["source"],
                             f"Known disagreement at {known[key]['d_um']:g} µm (recorded "
                             f"{known[key]['measured']:g}, may move {known[key]['tolerance']:g}): "
                             f"{known[key]['reason']}" if verdict != "pass" and key in known else "",
                             f"Reference's own scatter σ_ref = {check['tolerance']['reference_std']['value']:g}:"
                             f" {check['tolerance']['reference_std']['source']}"
                             if check["tolerance"].get("reference_std") else "")})
    return pd.DataFrame(rows, columns=COLUMNS)


def sentences(*parts):
    """Texts joined as sentences: a full stop after each that lacks one (a study's tolerance
    source need not end with one), empty parts left out."""
    parts = [str(p).strip() for p in parts if p and str(p).strip()]
    return " ".join(p if p.endswith((".", "!", "?")) or k == len(parts) - 1 else p + "."
                    for k, p in enumerate(parts))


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
    second = table["verdict_with_reference"].fillna("").astype(str) if len(table) else pd.Series(dtype=str)
    with_ref = bool(second.str.len().gt(0).any())
    head = ["quantity", "d (µm)", "value", "seed std", "seeds", "reference", "difference",
            "tolerance", "verdict", "source"]
    if with_ref:  # the second verdict: the reference's own scatter added (never decides)
        head[-1:-1] = ["tolerance with σ_ref", "with σ_ref"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i, (_, r) in enumerate(table.iterrows()):
        suffix = {"table2": "", "coarse_limits": " (coarse limits)"}.get(r["against"], "")
        cells = [r["quantity"] + suffix,
                 _fmt(r["d_um"]), _fmt(r["value"]), _fmt(r["seed_std"], 2), str(r["n_seeds"]),
                 _fmt(r["reference"]), _fmt(r["difference"], 3), _fmt(r["tolerance"], 3),
                 r["verdict"], f"[{sources.index(r['tolerance_source']) + 1}]"]
        if with_ref:
            cells[-1:-1] = [_fmt(r["tolerance_with_reference"], 3), second.iloc[i] or "—"]
        lines.append("| " + " | ".join(cells) + " |")
    if sources:
        lines += ["", "Sources of the tolerances:", ""]
        lines += [f"- [{i}] {s}" for i, s in enumerate(sources, 1)]
    return "\n".join(lines) + "\n"


def _item(r):
    what = str(r["quantity"]).replace("_", " ")
    what += " (coarse limits)" if r["against"] == "coarse_limits" else ""
    if r["against"] == "settled":
        return f"{what} at {_fmt(r['d_um'])} µm: {r['value']}, not settled"
    ref = r["reference"] if isinstance(r["reference"], str) else _fmt(r["reference"])
    return (f"{what} at {_fmt(r['d_um'])} µm: {_fmt(r['value'])} against {ref} "
            f"(difference {_fmt(r['difference'], 3)}, tolerance {_fmt(r['tolerance'], 3)})")


def statement(table):
    """The report's verdict: the check's own outcome (passed()) stated once with the count of
    each verdict, then the values that are not plain agreements, by verdict: breaches, known
    disagreements (with their recorded values and reasons), any other verdict under its own
    name. The agreements are counted, not repeated: the check table lists every value."""
    ok = passed(table)
    head = f"**The reference check {'PASSED' if ok else 'FAILED'}**"
    no_ref = table[table["verdict"] == NO_REFERENCE]
    no_ref_text = ("\n\nThe paper gives no value at "
                   + ", ".join(_fmt(d) for d in dict.fromkeys(no_ref["d_um"]))
                   + " µm, so nothing is checked there." if len(no_ref) else "")
    table = table[table["verdict"] != NO_REFERENCE]
    if table.empty:  # nothing checked: no verdict (a study of variants compares them instead)
        return "No quantity was checked against the paper." + no_ref_text + "\n"
    verdicts = table["verdict"].astype(str)
    groups = {"pass": [], KNOWN: [], "fail": [], "other": {}}
    for (_, r), v in zip(table.iterrows(), verdicts):
        if v == "pass" or v == KNOWN:
            groups[v].append(r)
        elif v.startswith("FAIL"):
            groups["fail"].append(r)
        else:
            groups["other"].setdefault(v, []).append(r)
    n = len(table)
    counts = [f"{len(groups['pass'])} of {n} checked values agree with the paper within tolerance"]
    if groups[KNOWN]:
        counts.append(f"{len(groups[KNOWN])} {'is a' if len(groups[KNOWN]) == 1 else 'are'} "
                      f"known disagreement{'s' if len(groups[KNOWN]) > 1 else ''}")
    if groups["fail"]:
        counts.append(f"{len(groups['fail'])} fail{'s' if len(groups['fail']) == 1 else ''}")
    for v, rows in groups["other"].items():
        counts.append(f"{len(rows)} {v}")
    out = [head + ": " + ", ".join(counts) + ". The check table below lists every checked value."]

    def section(title, rows, extra=lambda r: ""):
        if rows:
            out.append("")
            out.append(title)
            out.append("")
            out.extend(f"- {_item(r)}{extra(r)}" for r in rows)

    section("Failing (outside tolerance, no value or reference, or not settled):", groups["fail"],
            lambda r: f": {r['verdict']}" if r["verdict"] != "FAIL" else "")
    section("Known disagreements (recorded with the check; it fails if one moves beyond its "
            "own tolerance):", groups[KNOWN], lambda r: _known_note(r["tolerance_source"]))
    for v, rows in groups["other"].items():
        section(f"{v[:1].upper()}{v[1:]}:", rows)
    return "\n".join(out) + second_verdict_line(table) + no_ref_text + "\n"


def _known_note(source):
    """The recorded part of a known disagreement's source (compare() appends it; the
    reference's scatter, appended after it, is the check table's note, not repeated here)."""
    marker, after = " Known disagreement at ", " Reference's own scatter"
    if marker not in source:
        return ""
    note = source[source.index(marker) + 1:]
    return f". {note[:note.index(after)] if after in note else note}"


def second_verdict_line(table):
    """The verdict with the reference's own scatter added, where a check gives one (it never
    decides the check): how many of those values agree, and which do not."""
    second = table["verdict_with_reference"].fillna("").astype(str) if len(table) else pd.Series(dtype=str)
    rows = table[second.isin(["pass", "outside"])]
    if rows.empty:
        return ""
    outside = rows[rows["verdict_with_reference"] == "outside"]
    names = "; ".join(f"{str(r['quantity']).replace('_', ' ')} at {_fmt(r['d_um'])} µm"
                      for _, r in outside.iterrows())
    return (f"\n\nWith the paper's own scatter σ_ref added to ours (the second verdict, which never "
            f"decides the check), {len(rows) - len(outside)} of {len(rows)} values agree with the paper"
            + (f"; outside: {names}." if names else "."))
