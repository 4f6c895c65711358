"""Least-squares fits of the paper's Eq. 10 and Eq. 13 (used by the fit scripts and tests).

Eq. 10: N = N0 (1 + m (1-eps)^4) / (1 + n (1-eps)^4)          (mean coordination vs porosity)
Eq. 13: eps = eps0 + (1 - eps0) exp(alpha chi^beta)            (porosity vs force ratio)

Both have three parameters, so a fit needs at least four distinct points; with fewer, or
when the optimiser fails, the result says so (status) instead of inventing numbers.
An Eq. 13 optimum that is a flat line (the data's trend has the other sign of beta) counts as
a failure too: no curve is drawn or tabulated for it.
"""
import math

import numpy as np
from scipy.optimize import curve_fit

MIN_POINTS = 4
# Below this share of the porosity's variance explained, an Eq. 13 "fit" is the mean porosity
# drawn as a flat line (the exponential term driven to zero), not the curve: reported as a
# failed fit. (The β < 0 fit to table2_recommended's nine sizes explains 98.5 %.)
MIN_VARIANCE_EXPLAINED = 0.01


def eq10(eps, n0, m, n):
    s4 = (1.0 - np.asarray(eps, dtype=float)) ** 4
    return n0 * (1.0 + m * s4) / (1.0 + n * s4)


def eq13(chi, eps0, alpha, beta):
    chi = np.asarray(chi, dtype=float)
    return eps0 + (1.0 - eps0) * np.exp(alpha * chi ** beta)


def _result(status, names, popt=None, perr=None, x=None, y=None, model=None):
    out = {"status": status, "n_points": 0 if x is None else int(len(x))}
    for k, name in enumerate(names):
        out[name] = float(popt[k]) if popt is not None else math.nan
        out[name + "_err"] = float(perr[k]) if perr is not None else math.nan
    if popt is not None:
        resid = y - model(x, *popt)
        out["rms_residual"] = float(np.sqrt(np.mean(resid ** 2)))
        out["sse"] = float(np.sum(resid ** 2))
    else:
        out["rms_residual"] = math.nan
        out["sse"] = math.nan
    return out


def _clean(x, y):
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    return x[ok], y[ok]


def fit_eq10(porosity, coordination):
    """Fit Eq. 10; returns dict with N0, m, n (+ _err), rms_residual, status."""
    names = ["N0", "m", "n"]
    x, y = _clean(porosity, coordination)
    if len(np.unique(np.round(x, 6))) < MIN_POINTS:
        return _result(f"not fitted: fewer than {MIN_POINTS} distinct porosities", names, x=x)
    # Start: N0 ~ coordination at the loosest packing, m/n ratio from the densest.
    n0 = max(float(y[np.argmax(x)]), 0.5)
    p0 = [n0, 50.0, 50.0 * n0 / max(float(y[np.argmin(x)]), 0.5)]
    try:
        popt, pcov = curve_fit(eq10, x, y, p0=p0, bounds=([0.0, 0.0, 0.0], [20.0, 1e5, 1e5]),
                               maxfev=20000)
    except (RuntimeError, ValueError) as err:
        return _result(f"not fitted: {err}", names, x=x)
    perr = np.sqrt(np.clip(np.diag(pcov), 0, None)) if np.all(np.isfinite(pcov)) else None
    return _result("fitted", names, popt, perr, x, y, eq10)


def fit_eq13(chi, porosity, beta_sign):
    """Fit Eq. 13 with beta of the given sign (-1 or +1); alpha < 0 either way.

    beta < 0: eps rises from eps0 (chi -> 0) towards 1 as chi grows.
    beta > 0: eps falls from 1 (chi -> 0) towards eps0 as chi grows.
    """
    names = ["eps0", "alpha", "beta"]
    x, y = _clean(chi, porosity)
    keep = x > 0
    x, y = x[keep], y[keep]
    if len(np.unique(np.round(np.log10(x), 6))) < MIN_POINTS:
        return _result(f"not fitted: fewer than {MIN_POINTS} distinct force ratios", names, x=x)
    if beta_sign < 0:
        bounds = ([0.0, -1e4, -5.0], [1.0, 0.0, -1e-3])
        p0 = [min(float(np.min(y)), 0.99) * 0.99, -5.0, -0.3]
    else:
        bounds = ([0.0, -1e4, 1e-3], [1.0, 0.0, 5.0])
        p0 = [min(float(np.min(y)), 0.99) * 0.99, -5.0, 0.3]
    try:
        popt, pcov = curve_fit(eq13, x, y, p0=p0, bounds=bounds, maxfev=20000)
    except (RuntimeError, ValueError) as err:
        return _result(f"not fitted: {err}", names, x=x)
    explained = variance_explained(y, eq13(x, *popt))
    if not explained >= MIN_VARIANCE_EXPLAINED:
        return _result(f"not fitted: the optimiser ended on a flat line (it explains "
                       f"{100 * max(explained, 0.0):.1f} % of the porosity's variance)", names, x=x)
    perr = np.sqrt(np.clip(np.diag(pcov), 0, None)) if np.all(np.isfinite(pcov)) else None
    return _result("fitted", names, popt, perr, x, y, eq13)


def variance_explained(y, model):
    """R², the share of y's variance about its mean that the model's values account for."""
    y = np.asarray(y, dtype=float)
    total = float(np.sum((y - y.mean()) ** 2))
    return 1.0 - float(np.sum((y - np.asarray(model)) ** 2)) / total if total > 0 else math.nan


def spearman_sign(x, y):
    """Sign of the rank correlation of y with x (+1 rising, -1 falling, 0 none/undefined)."""
    x, y = _clean(x, y)
    if len(x) < 3:
        return 0
    rx = np.argsort(np.argsort(x))
    ry = np.argsort(np.argsort(y))
    r = np.corrcoef(rx, ry)[0, 1]
    if not np.isfinite(r) or abs(r) < 1e-12:
        return 0
    return 1 if r > 0 else -1


def supported_beta_sign(neg, pos, trend):
    """Which sign of beta the data support: the fitted one with the smaller residual,
    reported together with the data's own trend (rising data need beta < 0)."""
    fitted = [(r["sse"], s) for r, s in ((neg, "negative"), (pos, "positive"))
              if r["status"] == "fitted"]
    if not fitted:
        return "undetermined (no fit)"
    best = min(fitted)[1]
    trend_word = {1: "rising", -1: "falling", 0: "flat or undetermined"}[trend]
    return f"{best} (smaller residual; porosity is {trend_word} with the force ratio)"


def coordination_column(columns, c):
    """The packstat summary column of mean coordination at critical separation c."""
    for col in columns:
        if col.startswith("coordination_mean_c"):
            try:
                if math.isclose(float(col[len("coordination_mean_c"):]), float(c), rel_tol=0, abs_tol=1e-9):
                    return col
            except ValueError:
                continue
    return None
