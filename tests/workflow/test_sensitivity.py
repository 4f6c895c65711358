"""The sensitivity table (workflow/scripts/sensitivitylib.py) on a synthetic trade-off table
and synthetic baseline analyses with known differences."""
import math

import pandas as pd
import pytest

import sensitivitylib as sl

BASE = {"sample": "slab", "floor_margin_d": 2.0, "surface_margin_d": 2.0,
        "contact_separation": 1.005}
REFERENCE = pd.DataFrame({"d_um": [20.0, 100.0], "porosity": [0.539, 0.409],
                          "coordination_mean": [4.17, 5.57]})


def tradeoff_row(variant, d_um, n, eps, cn, default=False, ref=(3, 0.002, 0.05)):
    return {"d_um": d_um, "variant": variant, "knob": "k_" + variant, "value": variant,
            "default": default, "status": "compared", "n_seeds": n, "settled": True,
            "steps_mean": 1000, "porosity_mean": eps, "porosity_std": 0.002,
            "coordination_mean_mean": cn, "coordination_mean_std": 0.05,
            "porosity_difference": eps - 0.54, "coordination_difference": cn - 4.8,
            "reference_n_seeds": ref[0], "reference_porosity_std": ref[1],
            "reference_coordination_std": ref[2], "note": ""}


def write_analysis(root, d_um, seed, eps, cn, cn_at_1_02, sphere_eps, sphere_cn):
    adir = root / f"variant~baseline/d_um~{d_um:g}/seed~{seed}/analysis"
    adir.mkdir(parents=True)
    pd.DataFrame([{"porosity": eps, "coordination_mean": cn}]).to_csv(adir / "summary.csv", index=False)
    # N̄ at c = 1.02 from a two-bin distribution with the wanted mean: k and k+1.
    k = math.floor(cn_at_1_02)
    frac = cn_at_1_02 - k
    rows = [{"c": 1.005, "coordination": 4, "count": 1, "fraction": 1.0},
            {"c": 1.02, "coordination": k, "count": 1, "fraction": 1 - frac},
            {"c": 1.02, "coordination": k + 1, "count": 1, "fraction": frac}]
    pd.DataFrame(rows).to_csv(adir / "coordination.csv", index=False)
    pd.DataFrame([
        {"sample": "slab", "floor_margin_d": 2, "surface_margin_d": 2, "n_sample": 600,
         "porosity": eps, "coordination_mean": cn},
        {"sample": "sphere", "floor_margin_d": 2, "surface_margin_d": 2, "n_sample": 200,
         "porosity": sphere_eps, "coordination_mean": sphere_cn},
    ]).to_csv(adir / "sample_sensitivity.csv", index=False)
    return adir


def test_physics_difference_has_the_unpaired_standard_error_and_the_paper_gap(tmp_path):
    tradeoff = pd.DataFrame([tradeoff_row("baseline", 20, 3, 0.54, 4.8, default=True),
                             tradeoff_row("mu", 20, 1, 0.53, 4.5)])
    dirs = [write_analysis(tmp_path, 20, s, 0.54, 4.8, 5.3 + 0.1 * s, 0.55, 4.7) for s in (1, 2, 3)]
    tab = sl.sensitivity_table(tradeoff, dirs, BASE, REFERENCE)
    mu = tab[tab["variant"] == "mu"].iloc[0]
    assert mu["coordination_difference"] == pytest.approx(-0.3)
    assert mu["coordination_se"] == pytest.approx(0.05 * math.sqrt(1 + 1 / 3))
    assert mu["coordination_z"] == pytest.approx(-0.3 / (0.05 * math.sqrt(4 / 3)))
    assert mu["paper_coordination_gap"] == pytest.approx(4.17 - 4.8)
    assert mu["closes_coordination_gap"] == pytest.approx(-0.3 / (4.17 - 4.8))
    assert "baseline" not in set(tab["variant"])  # the baseline is not a factor


def test_measurement_factors_are_paired_over_the_baselines_seeds(tmp_path):
    tradeoff = pd.DataFrame([tradeoff_row("baseline", 20, 3, 0.54, 4.8, default=True)])
    dirs = [write_analysis(tmp_path, 20, s, 0.54, 4.0 + 0.1 * s, 5.0 + 0.1 * s + 0.01 * s * s,
                           0.55 + 0.001 * s, 4.0) for s in (1, 2, 3)]
    tab = sl.sensitivity_table(tradeoff, dirs, BASE, REFERENCE)
    c = tab[(tab["factor"] == "contact criterion c") & (tab["value"] == "1.02")].iloc[0]
    diffs = [1.0 + 0.01 * s * s for s in (1, 2, 3)]  # N̄(1.02) − N̄(1.005) per seed
    assert c["coordination_difference"] == pytest.approx(sum(diffs) / 3)
    assert c["coordination_se"] == pytest.approx(pd.Series(diffs).std() / math.sqrt(3))
    sphere = tab[tab["factor"] == "sample"].iloc[0]
    assert sphere["porosity_difference"] == pytest.approx(0.012)  # mean of 0.55 + 0.001 s − 0.54
    assert sphere["kind"] == "measurement"


def test_one_baseline_seed_gives_no_standard_error_rather_than_a_false_one(tmp_path):
    tradeoff = pd.DataFrame([tradeoff_row("baseline", 100, 1, 0.41, 5.2, default=True, ref=(1, float("nan"), float("nan"))),
                             tradeoff_row("mu", 100, 1, 0.42, 5.0, ref=(1, float("nan"), float("nan")))])
    dirs = [write_analysis(tmp_path, 100, 1, 0.41, 5.2, 6.0, 0.42, 5.1)]
    tab = sl.sensitivity_table(tradeoff, dirs, BASE, REFERENCE)
    assert tab["coordination_se"].isna().all()
    assert tab["coordination_z"].isna().all()
    md = sl.to_markdown(tab, tradeoff, REFERENCE)
    assert "100 µm: the 5 largest effects on N̄" in md
