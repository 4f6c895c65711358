"""Whether the force-ratio study's routes collapse onto the size route (forceratiolib): a
synthetic aggregate whose porosity and N̄ are functions of χ alone (collapse), and one where
the Hamaker route at 100 µm packs looser than the size route at the same χ (no collapse, at
the ratios of those points only)."""
import math

import numpy as np
import pandas as pd
import pytest

import forceratiolib as frl

HAMAKER, DENSITY = "material.hamaker_j", "material.density_kg_m3"
SIZES = [1, 2, 5, 10, 20, 50, 100, 200, 1000]
SCENE = {f"{d:g}": {HAMAKER: 6.5e-20, DENSITY: 2500} for d in SIZES}
PAPER = pd.read_csv(frl.__file__.replace("workflow/scripts/forceratiolib.py", "paper/reference/eq13.csv"))
STD = 0.004  # seed std of ε; N̄'s is 10 times it


def measures(chi):
    """A smooth made-up curve near Table II's (ε from 0.84 at 1 µm to 0.38 at 1000 µm)."""
    eps = 0.38 + 0.47 / (1 + np.exp(-(np.log10(chi) - 3.3) / 0.5))
    return eps, 6.0 - 4.0 * (eps - 0.38) / 0.47


def row(d, factor_h=1.0, factor_rho=1.0, shift=0.0):
    chi = 2.1e5 * factor_h / factor_rho / d ** 2
    eps, cn = measures(chi)
    return {HAMAKER: 6.5e-20 * factor_h, DENSITY: 2500 * factor_rho, "d_um": d, "n_seeds": 2,
            "porosity_mean": eps + shift, "porosity_std": STD,
            "coordination_mean_mean": cn - 10 * shift, "coordination_mean_std": 10 * STD,
            "chi_v_mean_mean": chi, "chi_v_mean_std": 0.05 * chi,
            "chi_v_prime_mean_mean": 3 * chi, "chi_v_prime_mean_std": 0.15 * chi}


def aggregate(shift_hamaker_100=0.0):
    rows = [row(d) for d in SIZES]
    for d in (10, 100):
        rows += [row(d, factor_h=f, shift=shift_hamaker_100 if d == 100 else 0.0)
                 for f in (0.1, 10 ** -0.5, 10 ** 0.5, 10)]
        rows += [row(d, factor_rho=f) for f in (0.25, 0.5, 2, 4)]
    return pd.DataFrame(rows)


def test_routes_are_named_by_the_keys_they_move():
    names = frl.routes(aggregate(), SCENE)
    assert (names == "size").sum() == 9
    assert (names == "Hamaker constant").sum() == 8 and (names == "density").sum() == 8


def test_interpolation_in_log_chi_with_weighted_errors():
    value, err, interp = frl.interpolate(np.log10([1, 100]), [0.4, 0.6], [0.01, 0.03], 1.0)
    assert value == pytest.approx(0.5) and err == pytest.approx(math.hypot(0.005, 0.015))
    assert interp == 0.0
    assert math.isnan(frl.interpolate(np.log10([1, 100]), [0.4, 0.6], [0.01, 0.03], 2.5)[0])
    # On a straight stretch both cubics agree; on a bend they differ and say so.
    value, err, interp = frl.interpolate([0, 1, 2, 3], [0.4, 0.5, 0.6, 0.7], [0.01] * 4, 1.5)
    assert value == pytest.approx(0.55) and interp == pytest.approx(0, abs=1e-12)
    x = np.log10(2.1e5 / np.array(SIZES, float) ** 2)
    chi = 2.1e5 * 0.1 / 10 ** 2  # H_a × 0.1 at 10 µm, between 20 and 50 µm
    value, _, interp = frl.interpolate(x, measures(10 ** x)[0], np.zeros(9), math.log10(chi))
    assert 0 < interp and abs(value - measures(chi)[0]) < 2 * interp


def test_routes_that_collapse_give_collapse():
    agg = aggregate()
    result = frl.compare(agg, SCENE, "mean", PAPER)
    assert len(result) == 2 * 16
    assert frl.verdicts(result, "chi_v") == {"porosity": "collapse", "coordination_mean": "collapse"}
    # A point on a function of χ differs from the interpolated size route only by its curvature.
    inside = result[result["porosity_verdict"] != "outside the size route"]
    assert len(inside) >= 24
    assert (inside["porosity_z"].abs() <= frl.ON).all()
    text = frl.report(result, SCENE, "mean", agg["n_seeds"])
    assert "Verdict (χ_v (Eq. 11)): ε: collapse" in text
    assert "| Hamaker constant | 100 | Hamaker constant 6.5e-21 J (× 0.1) |" in text
    assert "With two seeds at some points a seed std rests on one degree of freedom" in text


def test_routes_that_leave_the_size_route_are_flagged_where_they_do():
    shift = 6 * STD  # beyond MARGINAL combined errors (seed errors ~ STD/√2 each)
    result = frl.compare(aggregate(shift_hamaker_100=shift), SCENE, "mean", PAPER)
    assert frl.verdicts(result, "chi_v") == {"porosity": "no collapse", "coordination_mean": "no collapse"}
    flagged = result[(result["ratio"] == "chi_v") & (result["porosity_verdict"] == frl.OFF)]
    assert set(flagged["route"]) == {"Hamaker constant"} and set(flagged["d_um"]) == {100}
    # The shift comes back, up to the interpolation's error on this curve (PCHIP against the
    # curve itself: under 0.003 at every point of this grid).
    assert np.allclose(flagged["porosity_diff"], shift, atol=0.003)
    others = result[(result["ratio"] == "chi_v") & ~((result["route"] == "Hamaker constant")
                                                      & (result["d_um"] == 100))]
    assert (others["porosity_verdict"].isin(["on the curve", "outside the size route"])).all()
    text = frl.statement(result, "chi_v", "χ_v (Eq. 11)")
    assert "Size matters beyond the force ratio at: Hamaker constant at 100 µm" in text
    assert "ε: no collapse" in text


def test_the_papers_curve_is_evaluated_at_each_point():
    result = frl.compare(aggregate(), SCENE, "mean", PAPER)
    r = result[result["ratio"] == "chi_v"].iloc[0]
    assert r["eq13_porosity"] == pytest.approx(0.386 + 0.614 * math.exp(-7.750 * r["chi"] ** -0.256))
    r = result[result["ratio"] == "chi_v_prime"].iloc[0]  # the β < 0 reading of Eq. 12's fit
    assert r["eq13_porosity"] == pytest.approx(0.386 + 0.614 * math.exp(-14.278 * r["chi"] ** -0.2916))


def test_one_seed_has_no_error_and_no_verdict():
    agg = aggregate().assign(n_seeds=1, porosity_std=np.nan, coordination_mean_std=np.nan)
    result = frl.compare(agg, SCENE, "mean", PAPER)
    assert set(result["porosity_verdict"]) <= {"no seed error", "outside the size route"}
    assert frl.verdicts(result, "chi_v")["porosity"] == "undecided"
