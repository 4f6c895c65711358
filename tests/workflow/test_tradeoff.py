"""The trade-off comparison (workflow/scripts/tradeofflib.py) on synthetic runs written by
fake_tools, with porosity, coordination, g(r), steps and wall time set to known values."""
import math

import h5py
import numpy as np
import pandas as pd
import pytest

import fake_tools
import tradeofflib as tl

SETTINGS = {
    "reference": "reference", "baseline": "defaults",
    "thresholds": {"porosity": 0.01, "coordination_mean": 0.1}, "rdf_range_d": [0.8, 3.0],
    "contact_separation": 1.005, "sizes": [1, 100, 1000], "seeds": [1, 2],
    "overrides": {"time_step.safety_factor": 0.02},
    "variants": [
        {"name": "reference", "set": {}, "note": "explicit at 1 µm is infeasible (~1e9 steps)",
         "sizes": [100, 1000]},
        {"name": "defaults", "knob": "combined", "set": {"time_step.safety_factor": 0.05},
         "sizes": [100, 1000], "note": "explicit"},
        {"name": "implicit", "knob": "integrator.scheme", "value": "implicit_dashpot", "set": {}},
        {"name": "fast", "knob": "time_step.safety_factor", "value": 0.4, "default": False, "set": {}},
        {"name": "small_n", "knob": "particles.count", "value": 256, "candidate": False, "set": {}},
    ],
}
# (variant, d_um) -> porosity offset, coordination offset, g(r) offset, steps, wall time
TRUTH = {
    ("reference", 100): (0.0, 0.0, 0.0, 100000, 100.0),
    ("defaults", 100): (0.001, 0.01, 0.0, 40000, 40.0),
    ("implicit", 100): (0.002, -0.02, 0.05, 20000, 25.0),   # within: cheapest candidate
    ("fast", 100): (0.03, 0.0, 0.2, 5000, 6.0),             # porosity off by 0.03: not within
    ("small_n", 100): (0.0, 0.0, 0.0, 20000, 5.0),          # within, cheapest, not a candidate
    ("reference", 1000): (0.0, 0.0, 0.0, 50000, 50.0),
    ("defaults", 1000): (0.0, 0.0, 0.0, 50000, 49.0),
    ("implicit", 1000): (0.0, 0.3, 0.0, 50000, 30.0),       # coordination off: not within
    ("fast", 1000): (0.0, 0.0, 0.0, 10000, 20.0),           # within, but one seed did not settle
    ("small_n", 1000): (0.0, 0.0, 0.0, 50000, 10.0),
    ("implicit", 1): (0.0, 0.0, 0.0, 1e6, 1000.0),          # no reference at 1 µm
    ("fast", 1): (0.0, 0.0, 0.0, 2e5, 200.0),
    ("small_n", 1): (0.0, 0.0, 0.0, 1e6, 300.0),
}
SEED_NOISE = {1: -0.002, 2: 0.002}  # porosity of seed 1 / 2 around the mean (std 0.0028)
CN_NOISE = {1: -0.05, 2: 0.05}      # mean coordination likewise (std 0.071)


def _edit_csv(path, **values):
    df = pd.read_csv(path)
    for k, v in values.items():
        df[k] = v
    df.to_csv(path, index=False)


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    root = tmp_path_factory.mktemp("tradeoff") / "runs"
    packings, analyses = [], []
    for (name, d_um), (deps, dcn, dg, steps, wall) in TRUTH.items():
        for seed in (1, 2):
            run = root / f"variant~{name}" / f"d_um~{d_um:g}" / f"seed~{seed}"
            run.mkdir(parents=True)
            scene = {"particles": {"diameter_m": d_um * 1e-6, "count": 64}, "run": {"seed": seed}}
            fake_tools.write_packing(run / "packing.h5", scene)
            with h5py.File(run / "packing.h5", "r+") as f:
                f["provenance"].attrs["steps"] = steps
                f["provenance"].attrs["wall_time_s"] = wall
                if (name, d_um, seed) == ("fast", 1000, 2):
                    f["provenance"].attrs["stop_reason"] = "max_time"
            fake_tools.write_analysis(run / "analysis", run / "packing.h5", [1.005], 1.005)
            _edit_csv(run / "analysis" / "summary.csv", porosity=0.4 + deps + SEED_NOISE[seed],
                      coordination_mean=5.5 + dcn + CN_NOISE[seed])
            r = np.arange(0.01, 5.0, 0.02)
            pd.DataFrame({"r_d": r, "g": np.where(r < 0.5, 0, 1 + dg), "n_within": 0}).to_csv(
                run / "analysis" / "rdf.csv", index=False)
            k = np.arange(0, 13)
            frac = np.where(k == 6, 1.0, 0.0) if dcn < 0.2 else np.where(k == 7, 1.0, 0.0)
            pd.DataFrame({"c": 1.005, "coordination": k, "count": frac * 100,
                          "fraction": frac}).to_csv(run / "analysis" / "coordination.csv", index=False)
            packings.append(str(run / "packing.h5"))
            analyses.append(str(run / "analysis"))
    runs = tl.load_runs(analyses, packings)
    curves = tl.load_curves(analyses, 1.005)
    table = tl.compare(runs, curves, SETTINGS)
    return runs, table


def row(table, name, d_um):
    part = table[(table["variant"] == name) & (table["d_um"] == d_um)]
    assert len(part) == 1
    return part.iloc[0]


def test_variant_of_reads_the_path():
    assert tl.variant_of("results/t/runs/variant~implicit_sf0.2/d_um~10/seed~1/analysis") == "implicit_sf0.2"
    with pytest.raises(ValueError):
        tl.variant_of("results/t/runs/d_um~10/seed~1/analysis")


def test_runs_keep_variants_apart(synthetic):
    runs, _ = synthetic
    assert len(runs) == 2 * len(TRUTH)
    assert set(runs["variant"]) == {"reference", "defaults", "implicit", "fast", "small_n"}
    assert (runs[(runs["variant"] == "implicit") & (runs["d_um"] == 100)]["prov_steps"] == 20000).all()


def test_differences_distances_and_speedups(synthetic):
    _, t = synthetic
    r = row(t, "implicit", 100)
    assert r["status"] == "compared"
    assert r["porosity_difference"] == pytest.approx(0.002)
    assert r["coordination_difference"] == pytest.approx(-0.02)
    assert r["rdf_rms"] == pytest.approx(0.05)          # g offset by 0.05 over [0.8, 3] d
    assert r["rdf_l1"] == pytest.approx(0.05 * 2.2)    # 110 bins of 0.02 d
    assert r["coordination_tvd"] == pytest.approx(0.0)
    assert r["steps_speedup"] == pytest.approx(5.0) and r["wall_speedup"] == pytest.approx(4.0)
    assert r["steps_speedup_vs_baseline"] == pytest.approx(2.0)
    assert r["reference_porosity_std"] == pytest.approx(0.004 / math.sqrt(2))
    assert r["reference_n_seeds"] == 2 and bool(r["within"])
    assert row(t, "implicit", 1000)["coordination_tvd"] == pytest.approx(1.0)
    ref = row(t, "reference", 100)
    assert ref["status"] == "reference" and ref["rdf_rms"] == 0 and ref["steps_speedup"] == 1


def test_within_tolerance_needs_threshold_spread_and_rest(synthetic):
    _, t = synthetic
    assert not bool(row(t, "fast", 100)["porosity_within"])      # 0.03 > 0.01
    assert not bool(row(t, "implicit", 1000)["coordination_within"])  # 0.3 > 0.1
    fast = row(t, "fast", 1000)
    assert bool(fast["porosity_within"]) and bool(fast["coordination_within"])
    assert not bool(fast["within"]) and "max_time" in fast["stop_reasons"]
    # with two reference seeds the spread also bounds the difference
    assert tl._within(0.004, 0.01, 0.003, 2) is False
    assert tl._within(0.004, 0.01, 0.003, 1) is True
    assert tl._within(math.nan, 0.01, 0.003, 1) is False


def test_missing_comparisons_are_said_not_invented(synthetic):
    _, t = synthetic
    r = row(t, "implicit", 1)
    assert r["status"] == "no reference at this size"
    assert "infeasible" in r["note"]
    assert math.isnan(r["porosity_difference"]) and math.isnan(r["steps_speedup"])
    assert r["steps_mean"] == 1e6                     # its own numbers are still reported
    # limited by its sizes (the study's diameters_um) to other sizes: left out by design, not owed
    assert row(t, "defaults", 1)["status"] == "left out at this size"


def test_a_run_still_owed_is_not_run_and_each_note_stays_with_its_variant(synthetic):
    runs, _ = synthetic
    settings = dict(SETTINGS, variants=SETTINGS["variants"] + [
        {"name": "pending", "knob": "k", "value": 1, "set": {}, "note": "its own note"}])
    t = tl.compare(runs, tl.load_curves([], 1.005), settings)
    assert {row(t, "pending", d)["status"] for d in (1, 100, 1000)} == {"not run"}
    md = tl.to_markdown(t, tl.recommend(t), settings)
    assert "- 100 µm, not run: `pending` (its own note)\n" in md
    assert ("- 1 µm, left out at this size: `reference` (explicit at 1 µm is infeasible "
            "(~1e9 steps)), `defaults` (explicit)\n") in md


def test_recommendation_and_markdown(synthetic):
    _, t = synthetic
    rec = tl.recommend(t).set_index("d_um")
    assert rec.at[100.0, "variant"] == "implicit"     # small_n is cheaper but not a candidate
    assert rec.at[1000.0, "variant"] == "defaults"    # implicit off in N̄, fast unsettled
    assert rec.at[1.0, "variant"] is None and "no comparison" in rec.at[1.0, "reason"]
    md = tl.to_markdown(t, tl.recommend(t), SETTINGS)
    assert "| 100 | `implicit` |" in md
    assert "no comparison: reference not run at 1 µm: explicit at 1 µm is infeasible" in md
    assert "1 µm, left out at this size: `reference` (" in md
    assert "speed-up vs `defaults`" in md
    t.to_csv("/dev/null", index=False)
