"""The size-distribution study's figure (figures/fig_size_distribution.py) from a synthetic
aggregate: three median sizes, σ_g 1 (monosized) to 2, porosity and N̄ against σ_g, one series
a size, and each size class's N̄ where the table has it."""
import numpy as np
import pandas as pd
from matplotlib.container import ErrorbarContainer

import figtest

DIST, SIGMA = "particles.size_distribution", "particles.lognormal.geometric_std"


def table(with_classes=True):
    rows = []
    for d in (1000.0, 20.0, 5.0):
        for sigma in (1.0, 1.2, 1.5, 2.0):
            r = {DIST: "monosized" if sigma == 1.0 else "lognormal",
                 SIGMA: 1.5 if sigma == 1.0 else sigma,  # the scene's unused default when monosized
                 "d_um": d, "n_seeds": 3,
                 "porosity_mean": 0.38 + 0.3 * (d < 100) - 0.02 * (sigma - 1),
                 "porosity_std": 0.005,
                 "coordination_mean_mean": 6.0 - 2 * (d < 100) + 0.1 * sigma,
                 "coordination_mean_std": 0.05}
            if with_classes:
                r["coordination_mean_class_small_mean"] = np.nan if sigma == 1.0 else r["coordination_mean_mean"] - sigma
                r["coordination_mean_class_small_std"] = 0.1
                r["coordination_mean_class_large_mean"] = np.nan if sigma == 1.0 else r["coordination_mean_mean"] + sigma
                r["coordination_mean_class_large_std"] = 0.1
            rows.append(r)
    return pd.DataFrame(rows)


def series(ax):
    return {c.get_label(): c for c in ax.containers if isinstance(c, ErrorbarContainer)}


def test_porosity_and_coordination_against_the_width_one_series_a_size():
    t = table()
    fig = figtest.load("fig_size_distribution").figure(t)
    eax, nax = figtest.panels(fig)
    assert eax.get_ylabel() == "porosity ε" and nax.get_ylabel() == "mean coordination number N̄"
    assert eax.get_xlabel() == "σ_g, geometric std of d (1: monosized)"
    assert sorted(series(eax)) == ["1000 µm median", "20 µm median", "5 µm median"]
    x, y = figtest.xy(series(eax)["20 µm median"].lines[0])
    np.testing.assert_allclose(x, [1.0, 1.2, 1.5, 2.0])  # monosized at 1, not its unused 1.5
    np.testing.assert_allclose(y, t[t["d_um"] == 20.0]["porosity_mean"])
    x, y = figtest.xy(series(nax)["5 µm median"].lines[0])
    np.testing.assert_allclose(y, t[t["d_um"] == 5.0]["coordination_mean_mean"])
    # Per size class: the lognormal widths only (a monosized packing has one class).
    small = series(nax)["5 µm, class small"].lines[0]
    np.testing.assert_allclose(figtest.xy(small)[0], [1.2, 1.5, 2.0])
    assert small.get_linestyle() == "--"
    assert len(series(nax)) == 3 * 3
    assert "dashed: N̄ of a size class" in nax.get_legend().get_title().get_text()
    assert "± 1 std over 3 seeds" in nax.get_legend().get_title().get_text()


def test_without_class_columns_only_the_overall_mean():
    fig = figtest.load("fig_size_distribution").figure(table(with_classes=False))
    _, nax = figtest.panels(fig)
    assert sorted(series(nax)) == ["1000 µm median", "20 µm median", "5 µm median"]
    assert "dashed" not in nax.get_legend().get_title().get_text()


def test_of_five_classes_the_smallest_and_the_largest_are_drawn():
    t = table(with_classes=False)
    for k in range(5):
        t[f"coordination_mean_class_{k}_mean"] = np.where(t["d_um"] > 0, 2.0 + k, np.nan)
        t[f"coordination_mean_class_{k}_std"] = 0.1
    fig = figtest.load("fig_size_distribution").figure(t)
    _, nax = figtest.panels(fig)
    assert {k for k in series(nax) if k.startswith("5 µm, class")} == {"5 µm, class 0", "5 µm, class 4"}
