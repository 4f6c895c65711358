"""The finite-size study's figure (figures/fig_finite_size.py) from a synthetic finite-size
table (finitesizelib.compare on the synthetic runs of test_finite_size_report): ε and N̄ as
differences from the smallest N, and the wall time, against N on a log₂ axis, one colour a
size, one line style a route through the shared smallest N, standard-error bars, one-seed
points open, the bound's band, the smallest N's values in the legend."""
import numpy as np
import pytest
from matplotlib.container import ErrorbarContainer

import figtest
import finitesizelib
import test_finite_size_report as synthetic


def series(ax):
    return {c.get_label(): c for c in ax.containers if isinstance(c, ErrorbarContainer)}


def test_porosity_coordination_and_wall_time_against_n_by_route():
    table = finitesizelib.compare(synthetic.runs(), synthetic.SCENE)
    fig = figtest.load("fig_finite_size").figure(table)
    eax, nax, wax = figtest.panels(fig)
    assert eax.get_ylabel() == "ε − ε at the smallest N" and nax.get_ylabel() == "N̄ − N̄ at the smallest N"
    assert wax.get_ylabel() == "wall time a run (s)" and wax.get_xlabel() == "number of particles N"
    assert wax.get_xscale() == "log" and wax.get_yscale() == "log"
    assert wax.xaxis.get_transform().base == 2
    assert sorted(series(eax)) == sorted(f"{d} µm, {r} route" for d in (1000, 20, 2) for r in ("width", "height"))
    width = series(eax)["2 µm, width route"]
    x, y = figtest.xy(width.lines[0])
    np.testing.assert_allclose(x, [1024, 4096, 16384])  # through the shared N = 1024
    at = table[(table["d_um"] == 2) & table["route"].isin(["reference", "width"])].sort_values("n_particles")
    np.testing.assert_allclose(y, at["porosity"] - at["porosity"].iloc[0])
    assert y[-1] == pytest.approx(0.03)  # the 2 µm width route's move
    assert width.lines[0].get_linestyle() == "-" and width.lines[0].get_marker() == "o"
    height = series(nax)["1000 µm, height route"]
    x, y = figtest.xy(height.lines[0])
    np.testing.assert_allclose(x, [1024, 2048])
    assert height.lines[0].get_linestyle() == "--" and height.lines[0].get_marker() == "s"
    # Error bars: the standard errors, the one-seed point's scaled one included.
    segments = width.lines[2][0].get_segments()
    half = [abs(s[1][1] - s[0][1]) / 2 for s in segments]
    np.testing.assert_allclose(half, at["porosity_err"])
    one_seed = figtest.line_labelled(eax, "_one seed 2 µm, width route")
    assert figtest.xy(one_seed)[0].tolist() == [16384] and one_seed.get_markerfacecolor() == "white"
    # Same colour for a size in every panel and route.
    assert width.lines[0].get_color() == series(nax)["2 µm, height route"].lines[0].get_color()
    wall = figtest.line_labelled(wax, "20 µm, width route")
    np.testing.assert_allclose(figtest.xy(wall)[1],
                               table[(table["d_um"] == 20) & (table["route"] != "height")]
                               .sort_values("n_particles")["wall_time_s"])
    # The bound's band: ± 0.01 in ε, ± 0.1 in N̄ about zero.
    for ax, bound in ((eax, 0.01), (nax, 0.1)):
        bands = [p for p in ax.patches if p.get_label() == "_bound"]
        assert len(bands) == 1
        tr = bands[0].get_transform() - ax.transData
        ys = tr.transform(bands[0].get_path().vertices)[:, 1]
        np.testing.assert_allclose([ys.min(), ys.max()], [-bound, bound])
    legend = figtest.legend_texts(eax)
    assert "1000 µm: ε 0.380, N̄ 5.800 at N = 1024" in legend
    assert "width route" in legend and "height route" in legend
    figtest.legend_handles_have_samples(eax.get_legend())


def test_an_empty_table_says_so():
    import pandas as pd
    fig = figtest.load("fig_finite_size").figure(pd.DataFrame(columns=["d_um", "n_particles", "route"]))
    assert all("no data" in figtest.texts(ax) for ax in figtest.panels(fig))
