"""Eq. 10 and Eq. 13 fits on synthetic data with known parameters."""
import numpy as np
import pytest

import fitlib

PAPER_EPS = np.array([0.835, 0.783, 0.674, 0.580, 0.539, 0.457, 0.409, 0.387, 0.378])


def test_eq10_recovers_the_curve():
    rng = np.random.default_rng(1)
    eps = np.repeat(PAPER_EPS, 3) + rng.normal(0, 0.003, 27)
    n = fitlib.eq10(eps, 2.02, 87.38, 25.81) + rng.normal(0, 0.03, 27)
    r = fitlib.fit_eq10(eps, n)
    assert r["status"] == "fitted"
    # N0 is well determined (the loose end); m and n trade off, so test the curve.
    assert r["N0"] == pytest.approx(2.02, abs=0.15)
    grid = np.linspace(0.38, 0.84, 50)
    assert np.max(np.abs(fitlib.eq10(grid, r["N0"], r["m"], r["n"]) - fitlib.eq10(grid, 2.02, 87.38, 25.81))) < 0.1
    assert r["rms_residual"] < 0.05


def test_eq10_needs_four_sizes():
    r = fitlib.fit_eq10([0.4, 0.4, 0.6], [5.5, 5.6, 4.0])
    assert r["status"].startswith("not fitted") and np.isnan(r["N0"])


# Ranges where each curve varies: with the printed beta > 0 the porosity is already at eps0
# for chi > 0.1, so it rises only for chi << 1 (one reason to doubt the printed sign).
@pytest.mark.parametrize("sign,alpha,beta,lo,hi", [(-1, -7.75, -0.256, -1, 5.5),
                                                   (1, -14.278, 0.2916, -9, 0)])
def test_eq13_recovers_each_sign(sign, alpha, beta, lo, hi):
    rng = np.random.default_rng(2)
    chi = np.logspace(lo, hi, 27)
    eps = fitlib.eq13(chi, 0.386, alpha, beta) + rng.normal(0, 0.002, 27)
    r = fitlib.fit_eq13(chi, eps, sign)
    assert r["status"] == "fitted"
    assert r["eps0"] == pytest.approx(0.386, abs=0.02)
    assert r["beta"] == pytest.approx(beta, rel=0.25)
    other = fitlib.fit_eq13(chi, eps, -sign)
    trend = fitlib.spearman_sign(chi, eps)
    assert trend == (1 if sign < 0 else -1)
    neg, pos = (r, other) if sign < 0 else (other, r)
    verdict = fitlib.supported_beta_sign(neg, pos, trend)
    assert verdict.startswith("negative" if sign < 0 else "positive")


def test_eq13_rising_data_support_negative_beta_and_the_flat_line_is_no_fit():
    # Porosity rising with chi cannot take the beta > 0 shape (falling): the optimiser drives
    # the exponential to zero and returns the mean porosity, a flat line. That is no fit.
    chi = np.logspace(-1, 5, 9)
    eps = fitlib.eq13(chi, 0.38, -6.0, -0.25)
    pos = fitlib.fit_eq13(chi, eps, 1)
    assert pos["status"].startswith("not fitted: the optimiser ended on a flat line")
    assert np.isnan(pos["eps0"]) and np.isnan(pos["sse"])
    neg = fitlib.fit_eq13(chi, eps, -1)
    assert fitlib.variance_explained(eps, fitlib.eq13(chi, neg["eps0"], neg["alpha"], neg["beta"])) \
        >= fitlib.MIN_VARIANCE_EXPLAINED
    assert fitlib.supported_beta_sign(neg, pos, 1).startswith("negative")


def test_eq13_ignores_nonpositive_and_needs_points():
    r = fitlib.fit_eq13([0.0, -1.0, 1.0, 10.0, 100.0], [0.4, 0.4, 0.4, 0.5, 0.6], -1)
    assert r["status"].startswith("not fitted")
    assert fitlib.supported_beta_sign(r, r, 0) == "undetermined (no fit)"


def test_coordination_column():
    cols = ["porosity", "coordination_mean", "coordination_mean_c1.001", "coordination_mean_c1.005"]
    assert fitlib.coordination_column(cols, 1.005) == "coordination_mean_c1.005"
    assert fitlib.coordination_column(cols, 1.05) is None
