"""The reference check on synthetic aggregates: passes, breaches, missing values, spread."""
import math

import pandas as pd
import pytest

import checklib

TABLE2 = pd.DataFrame({"d_um": [100, 1000], "porosity": [0.409, 0.378],
                       "coordination_mean": [5.57, 5.98], "source": "paper"})
COARSE = pd.DataFrame({"name": ["random_dense", "random_loose"], "porosity": [0.36, 0.40],
                       "source": "lit"})
TOL = {"abs": 0.03, "source": "test tolerance, 3 x 0.01"}


def by_size(eps100, eps1000, std=float("nan"), n=1):
    return pd.DataFrame({"d_um": [100.0, 1000.0], "n_seeds": [n, n],
                         "porosity_mean": [eps100, eps1000], "porosity_std": [std, std],
                         "coordination_mean_mean": [5.6, 5.9],
                         "coordination_mean_std": [std, std]})


def test_within_tolerance_passes():
    t = checklib.compare(by_size(0.41, 0.39), TABLE2, COARSE, [{"quantity": "porosity", "tolerance": TOL}])
    assert list(t["verdict"]) == ["pass", "pass"]
    assert checklib.passed(t)
    assert t["difference"].iloc[1] == pytest.approx(0.012)


def test_breach_fails_and_says_so():
    t = checklib.compare(by_size(0.50, 0.39), TABLE2, COARSE, [{"quantity": "porosity", "tolerance": TOL}])
    assert list(t["verdict"]) == ["FAIL", "pass"]
    assert not checklib.passed(t)
    s = checklib.statement(t)
    assert s.count("FAILED") == 1 and "PASSED" not in s
    assert "porosity at 100 µm" in s and "porosity at 1000 µm" not in s  # agreements counted
    md = checklib.to_markdown(t)
    assert "| FAIL |" in md and "test tolerance, 3 x 0.01" in md


def test_edge_of_tolerance():
    t = checklib.compare(by_size(0.409 + 0.0299, 0.378 - 0.0301), TABLE2, COARSE,
                         [{"quantity": "porosity", "tolerance": TOL}])
    assert list(t["verdict"]) == ["pass", "FAIL"]


def test_missing_value_or_reference_fails():
    bs = by_size(float("nan"), 0.38)
    t = checklib.compare(bs, TABLE2, COARSE, [{"quantity": "porosity", "tolerance": TOL}])
    assert t["verdict"].iloc[0] == "FAIL (no value)"
    bs = pd.concat([bs, pd.DataFrame({"d_um": [3.0], "n_seeds": [1], "porosity_mean": [0.7]})])
    t = checklib.compare(bs, TABLE2, COARSE, [{"quantity": "porosity", "d_um": [3], "tolerance": TOL}],
                         require_all=True)
    assert t["verdict"].iloc[0] == "FAIL (no reference)"
    assert not checklib.passed(t)
    assert "require_all" in checklib.failure_reason(t)
    assert not checklib.passed(checklib.compare(bs.iloc[:0], TABLE2, COARSE, []))


def test_size_without_reference_is_listed_not_failed():
    """A study at sizes Table II does not have (3 and 500 µm) passes, one line per size."""
    bs = pd.DataFrame({"d_um": [3.0, 500.0], "n_seeds": [1, 1], "porosity_mean": [0.7, 0.38],
                       "coordination_mean_mean": [3.0, 5.9]})
    checks = [{"quantity": "porosity", "tolerance": TOL},
              {"quantity": "coordination_mean", "tolerance": TOL}]
    t = checklib.compare(bs, TABLE2, COARSE, checks)
    assert list(t["verdict"]) == [checklib.NO_REFERENCE] * 4
    assert checklib.passed(t) and checklib.failure_reason(t) is None
    assert checklib.no_reference_lines(t) == [
        "3 µm: no reference at this size (porosity, coordination_mean)",
        "500 µm: no reference at this size (porosity, coordination_mean)"]
    assert "no value at 3, 500 µm" in checklib.statement(t)
    strict = checklib.compare(bs, TABLE2, COARSE, checks, require_all=True)
    assert not checklib.passed(strict)


def test_breach_beside_a_size_without_reference_still_fails():
    bs = pd.DataFrame({"d_um": [3.0, 100.0], "n_seeds": [1, 1], "porosity_mean": [0.7, 0.5]})
    t = checklib.compare(bs, TABLE2, COARSE, [{"quantity": "porosity", "tolerance": TOL}])
    assert list(t["verdict"]) == [checklib.NO_REFERENCE, "FAIL"]
    assert not checklib.passed(t)
    assert "outside its tolerance" in checklib.failure_reason(t)


def test_seed_spread_widens_but_never_narrows():
    spec = {**TOL, "seed_spread_factor": 3}
    assert checklib.tolerance_for(spec, 0.001, 3) == 0.03
    assert checklib.tolerance_for(spec, 0.02, 3) == pytest.approx(3 * 0.02 * math.sqrt(4 / 3))
    assert checklib.tolerance_for(spec, float("nan"), 1) == 0.03
    t = checklib.compare(by_size(0.409 + 0.05, 0.378, std=0.02, n=3), TABLE2, COARSE,
                         [{"quantity": "porosity", "tolerance": spec}])
    assert t["verdict"].iloc[0] == "pass"


def test_coarse_limits():
    checks = [{"quantity": "porosity", "against": "coarse_limits", "d_um": [1000],
               "tolerance": {"abs": 0.01, "source": "test tolerance 0.01"}}]
    ok = checklib.compare(by_size(0.41, 0.385), TABLE2, COARSE, checks)
    assert ok["verdict"].iloc[0] == "pass" and ok["difference"].iloc[0] == 0
    bad = checklib.compare(by_size(0.41, 0.42), TABLE2, COARSE, checks)
    assert bad["verdict"].iloc[0] == "FAIL"
    assert bad["difference"].iloc[0] == pytest.approx(0.02)


def test_coordination_check():
    t = checklib.compare(by_size(0.41, 0.38), TABLE2, COARSE,
                         [{"quantity": "coordination_mean", "tolerance": {"abs": 0.05, "source": "test 0.05 tolerance"}}])
    assert list(t["verdict"]) == ["pass", "FAIL"]


def test_unsettled_runs_fail():
    runs = pd.DataFrame({"d_um": [100.0, 1000.0], "seed": [1, 1],
                         "prov_stop_reason": ["max_time", "settled"]})
    rows = checklib.settled_rows(runs)
    assert len(rows) == 1 and rows["verdict"].iloc[0] == "FAIL" and rows["d_um"].iloc[0] == 100
    assert "max_time, not settled" in checklib.statement(rows)


def test_table_survives_a_csv_round_trip(tmp_path):
    t = checklib.compare(by_size(0.41, 0.39), TABLE2, COARSE, [
        {"quantity": "porosity", "tolerance": TOL},
        {"quantity": "porosity", "against": "coarse_limits", "d_um": [1000], "tolerance": TOL}])
    t = pd.concat([checklib.settled_rows(pd.DataFrame({"d_um": [100.0], "seed": [2],
                                                        "prov_stop_reason": ["max_time"]})), t])
    t.to_csv(tmp_path / "c.csv", index=False)
    back = pd.read_csv(tmp_path / "c.csv")
    md = checklib.to_markdown(back)
    assert "| 0.41 |" in md and "0.36–0.4" in md and "max_time" in md
    assert not checklib.passed(back)


def _known_fixture(value, measured=5.18, tol=0.05):
    import pandas as pd
    by_size = pd.DataFrame({"d_um": [100.0], "n_seeds": [1], "coordination_mean_mean": [value],
                            "coordination_mean_std": [float("nan")]})
    table2 = pd.DataFrame({"d_um": [100.0], "coordination_mean": [5.57]})
    coarse = pd.DataFrame({"name": ["random_dense", "random_loose"], "porosity": [0.36, 0.40]})
    checks = [{"quantity": "coordination_mean",
               "tolerance": {"abs": 0.3, "source": "a test tolerance source"},
               "known_disagreements": [{"d_um": 100, "measured": measured, "tolerance": tol,
                                        "reason": "recorded in a test"}]}]
    return checklib.compare(by_size, table2, coarse, checks)


def test_known_disagreement_is_reported_not_failed():
    t = _known_fixture(5.19)
    assert t.loc[0, "verdict"] == checklib.KNOWN
    assert checklib.passed(t)
    assert "recorded in a test" in t.loc[0, "tolerance_source"]
    s = checklib.statement(t)
    assert s.count("PASSED") == 1 and "FAILED" not in s and "Failing" not in s
    assert "1 is a known disagreement" in s and "recorded in a test" in s


def test_known_disagreement_that_moves_fails():
    t = _known_fixture(5.05)
    assert t.loc[0, "verdict"].startswith("FAIL (moved")
    assert not checklib.passed(t)


def test_known_disagreement_that_resolves_passes():
    t = _known_fixture(5.50)
    assert t.loc[0, "verdict"] == "pass"


def test_statement_follows_the_check_once():
    # A pass, a known disagreement and a breach: one verdict (the check's), the values that
    # are not plain agreements each under its own heading.
    t = pd.concat([_known_fixture(5.19),
                   checklib.compare(by_size(0.50, 0.39), TABLE2, COARSE,
                                    [{"quantity": "porosity", "tolerance": TOL}])], ignore_index=True)
    s = checklib.statement(t)
    assert s.count("FAILED") == 1 and "PASSED" not in s
    assert "1 of 3 checked values agree" in s and "1 fails" in s
    fails, known = (s.index(h) for h in ("Failing", "Known disagreements"))
    assert fails < s.index("porosity at 100 µm") < known < s.index("coordination mean at 100 µm")
    assert "porosity at 1000 µm" not in s
    assert checklib.statement(t.iloc[:0]).startswith("No quantity was checked")  # no verdict over nothing


def test_footnotes_end_before_what_follows():
    md = checklib.to_markdown(checklib.compare(by_size(0.41, 0.39), TABLE2, COARSE,
                                               [{"quantity": "porosity", "tolerance": TOL}]))
    notes = md.rstrip("\n").split("\n")[-1]
    assert notes == "- [1] test tolerance, 3 x 0.01"
    empty = checklib.compare(by_size(0.41, 0.39).iloc[:0], TABLE2, COARSE, [])
    assert "Sources" not in checklib.to_markdown(empty)


def test_the_references_own_scatter_gives_a_second_verdict_never_the_first():
    by_size = pd.DataFrame({"d_um": [20.0, 100.0], "coordination_mean_mean": [4.80, 5.24],
                            "coordination_mean_std": [0.03, 0.05], "n_seeds": [3, 3]})
    table2 = pd.DataFrame({"d_um": [20.0, 100.0], "porosity": [0.539, 0.409],
                           "coordination_mean": [4.17, 5.57]})
    coarse = pd.DataFrame({"name": ["random_dense", "random_loose"], "porosity": [0.36, 0.40]})
    spec = {"abs": 0.1, "seed_spread_factor": 3, "source": "test tolerance, 3 x seed spread",
            "reference_std": {"value": 0.2, "source": "test: Table II about its Eq. 10"}}
    t = checklib.compare(by_size, table2, coarse, [{"quantity": "coordination_mean", "tolerance": spec}])
    # 3 sqrt(s² 4/3 + 0.2²): 20 µm 0.609 < |0.63|, 100 µm 0.634 > |−0.33|
    assert list(t["verdict"]) == ["FAIL", "FAIL"]
    assert t["tolerance_with_reference"].iloc[0] == pytest.approx(3 * math.sqrt(0.03 ** 2 * 4 / 3 + 0.04))
    assert list(t["verdict_with_reference"]) == ["outside", "pass"]
    assert not checklib.passed(t)
    md = checklib.to_markdown(t)
    assert "with σ_ref" in md and "Table II about its Eq. 10" in md


def _full_reproduction_check(root, schema, change=None):
    """The check of studies/table2_recommended.yaml on its published per-size means, with
    `change(by_size)` applied first, told the study's seeds per size as the workflow does."""
    import studylib
    study = studylib.load_study(root / "studies/table2_recommended.yaml", schema, root=root)
    seeds = {float(d): len(studylib.seeds_for(study, d)) for d in study["grid"]["diameters_um"]}
    by_size = pd.read_csv(root / "paper/published/table2_recommended/aggregate/summary_by_size.csv")
    if change:
        by_size = change(by_size)
    return checklib.compare(by_size, pd.read_csv(root / "paper/reference/table2.csv"),
                            pd.read_csv(root / "paper/reference/coarse_limits.csv"),
                            study["reference"]["checks"], seeds=seeds)


def test_full_reproduction_passes_on_its_recorded_disagreements(root, schema):
    t = _full_reproduction_check(root, schema)
    assert checklib.passed(t), t[["quantity", "d_um", "verdict"]]
    assert (t["verdict"] == checklib.KNOWN).sum() >= 1
    s = checklib.statement(t)
    assert "PASSED" in s and "known disagreement" in s and "σ_ref" in s  # both verdicts stated


@pytest.mark.parametrize("quantity, d_um, shift", [("coordination_mean", 20, 0.05),
                                                    ("coordination_mean", 1000, -0.08),
                                                    ("porosity", 50, 0.008)])
def test_full_reproduction_fails_when_a_recorded_value_moves(root, schema, quantity, d_um, shift):
    def move(by_size):
        by_size.loc[by_size["d_um"] == d_um, f"{quantity}_mean"] += shift
        return by_size
    t = _full_reproduction_check(root, schema, move)
    assert not checklib.passed(t)
    row = t[(t["quantity"] == quantity) & (t["d_um"] == d_um) & (t["against"] == "table2")]
    assert row["verdict"].item().startswith("FAIL (moved")


def test_full_reproduction_fails_when_a_size_is_missing(root, schema):
    t = _full_reproduction_check(root, schema, lambda b: b[b["d_um"] != 10])
    assert not checklib.passed(t)
    assert set(t.loc[t["d_um"] == 10, "verdict"]) == {"FAIL (no value)"}


def test_full_reproduction_fails_when_a_run_of_a_size_is_missing(root, schema):
    def one_seed_short(by_size):
        by_size.loc[by_size["d_um"] == 100, "n_seeds"] = 4
        return by_size
    t = _full_reproduction_check(root, schema, one_seed_short)
    assert not checklib.passed(t)
    assert set(t.loc[t["d_um"] == 100, "verdict"]) == {"FAIL (missing runs: 4 of 5 seeds)"}
