"""What each of the paper's figures shows, for a small known study: the Figure that each
figures/figNN_*.py builds from known tables (three sizes, 3 seeds; Table II's sizes where the
paper has values), checked through its artists: the data on its axes, its labels and titles,
the number of series, the legends' samples and the notes that say what an error bar is."""
import math

import h5py
import numpy as np
import pandas as pd
import pytest
from matplotlib.container import ErrorbarContainer

import figtest
from figtest import legend_texts, line_labelled, lines, panels, texts, xy

SIZES = [1000.0, 100.0, 5.0]
EPS = {1000.0: 0.38, 100.0: 0.41, 5.0: 0.66}        # porosity, seed mean
EPS_STD = {1000.0: 0.002, 100.0: 0.004, 5.0: 0.008}
CN = {1000.0: 5.9, 100.0: 5.3, 5.0: 3.4}             # N̄ at c = 1.005
CHI = {1000.0: 0.2, 100.0: 20.0, 5.0: 8e3}           # χ_v, mean over the sample
TABLE2 = pd.read_csv(figtest.ROOT / "paper/reference/table2.csv")
EQ10 = pd.read_csv(figtest.ROOT / "paper/reference/eq10.csv")
EQ13 = pd.read_csv(figtest.ROOT / "paper/reference/eq13.csv")


def summary_by_size(n_seeds=3):
    rows = []
    for d in SIZES:
        row = {"d_um": d, "n_seeds": n_seeds, "porosity_mean": EPS[d], "porosity_std": EPS_STD[d]}
        for c, k in ((1.005, 1.0), (1.05, 1.1)):
            row[f"coordination_mean_c{c:g}_mean"] = CN[d] * k
            row[f"coordination_mean_c{c:g}_std"] = 0.05
        for q, k in (("chi_v", 1.0), ("chi_v_prime", 3.0)):
            row[f"{q}_mean_mean"] = CHI[d] * k
            row[f"{q}_mean_std"] = 0.1 * CHI[d] * k
        rows.append(row)
    return pd.DataFrame(rows)


def curves(x_name, x, values):
    """A per-size curve table in aggregatelib.curves_by_size's layout: values(d, x) -> y."""
    rows = [{"d_um": d, x_name: xv, "n_seeds": 3, **{f"{k}_mean": f(d, xv) for k, f in values.items()},
             **{f"{k}_std": 0.01 for k in values}} for d in SIZES for xv in x]
    return pd.DataFrame(rows)


def test_fig04_porosity_ours_and_the_papers_and_their_difference():
    fig = figtest.load("fig04_porosity_vs_size").figure(summary_by_size(), TABLE2)
    top, bottom = panels(fig)
    paper = line_labelled(top, "paper (Table II)")
    np.testing.assert_allclose(xy(paper)[0], TABLE2["d_um"])
    np.testing.assert_allclose(xy(paper)[1], TABLE2["porosity"])
    ours = [c for c in top.containers if isinstance(c, ErrorbarContainer)]
    assert len(ours) == 1 and ours[0].get_label() == "this work (seed mean)"
    np.testing.assert_allclose(xy(ours[0].lines[0])[1], [EPS[d] for d in SIZES])
    assert legend_texts(top) == ["paper (Table II)", "this work (seed mean)"]
    assert top.get_legend().get_title().get_text() == "error bars: ± 1 std over 3 seeds"
    # The difference panel: ours minus Table II at the sizes both have, bars of 1 seed std.
    diff = [c for c in bottom.containers if isinstance(c, ErrorbarContainer)][0]
    paper_at = TABLE2.set_index("d_um")["porosity"]
    np.testing.assert_allclose(xy(diff.lines[0])[1], [EPS[d] - paper_at[int(d)] for d in SIZES])
    segments = diff.lines[2][0].get_segments()
    np.testing.assert_allclose([s[1][1] - s[0][1] for s in segments],
                               [2 * EPS_STD[d] for d in SIZES])
    assert top.get_xscale() == "log" and bottom.get_xlabel() == "particle diameter d (µm)"
    assert top.get_ylabel() == "porosity ε" and bottom.get_ylabel() == "ε − ε (paper)"


def test_fig04_one_seed_says_so():
    fig = figtest.load("fig04_porosity_vs_size").figure(
        summary_by_size(n_seeds=1).assign(porosity_std=math.nan), TABLE2)
    top = panels(fig)[0]
    assert top.get_legend().get_title().get_text() == "one seed: no error bars"
    assert not [c for c in top.containers if isinstance(c, ErrorbarContainer)]


def test_fig05_rdf_shifts_each_size_by_its_rank():
    rdf = curves("r_d", np.arange(0.01, 5.0, 0.02), {"g": lambda d, r: 1.0 + 0 * r,
                                                     "n_within": lambda d, r: r})
    fig = figtest.load("fig05_rdf").figure(rdf, 1.5, 4.0)
    (ax,) = panels(fig)
    for k, d in enumerate(SIZES):  # coarse at the top: shift 1.5 × (number of finer sizes)
        np.testing.assert_allclose(xy(line_labelled(ax, f"{d:g} µm"))[1], 1.0 + 1.5 * (2 - k))
    assert ax.get_ylim() == (-0.2, 1.5 * 2 + 4.0)
    assert "bands: ± 1 std over 3 seeds" in ax.get_title()
    assert [t for t in texts(ax)] == ["1000 µm", "100 µm", "5 µm"]


def test_fig06_one_panel_a_size_with_the_coarsest_for_comparison():
    theta = np.arange(0.5, 180, 1.0)
    peak = {1000.0: 0.08, 100.0: 0.06, 5.0: 0.03}
    ang = curves("theta_deg", theta, {"pdf": lambda d, t: peak[d] * (abs(t - 60) < 1)
                                      + 0.01 * (abs(t - 120) < 3) * (d >= 100)})
    fig = figtest.load("fig06_angles").figure(ang)
    axes = panels(fig)
    assert len(axes) == 3  # one panel a size (2 x 2 grid, the fourth hidden)
    assert [ax.get_title(loc="left") for ax in axes] == ["(a) 1000 µm", "(b) 100 µm", "(c) 5 µm"]
    for ax, d in zip(axes, SIZES):
        own = line_labelled(ax, f"{d:g} µm")
        assert own.get_color() == "k"
        np.testing.assert_allclose(xy(own)[1].max(), peak[d])
        greys = [ln for ln in lines(ax) if ln.get_label() == "1000 µm (coarsest)"]
        assert len(greys) == (0 if d == 1000.0 else 1)
    assert all(ax.get_xlim() == axes[0].get_xlim() for ax in axes)  # shared axes
    assert all(ax.get_ylim() == axes[0].get_ylim() for ax in axes)
    assert axes[0].get_xlim()[0] == 50.0  # starts before the first angle found (59.5°)
    assert "± 1 std over 3 seeds" in fig._suptitle.get_text()


def test_fig07_n_within_up_to_r_max():
    rdf = curves("r_d", np.arange(0.01, 5.0, 0.02), {"g": lambda d, r: 1.0,
                                                     "n_within": lambda d, r: r * (d / 1000)})
    fig = figtest.load("fig07_n_within").figure(rdf, 2.5)
    (ax,) = panels(fig)
    assert legend_texts(ax) == ["1000 µm", "100 µm", "5 µm"]
    x, y = xy(line_labelled(ax, "100 µm"))
    assert x.max() <= 2.5 and np.allclose(y, x * 0.1)
    assert ax.get_legend().get_title().get_text() == "bands: ± 1 std over 3 seeds"


def test_fig08_distribution_at_the_contact_separation_with_bars_above_markers():
    rows = [{"d_um": d, "c": c, "coordination": k, "n_seeds": 3,
             "fraction_mean": (k == round(CN[d])) * 1.0 if c == 1.005 else 0.5, "fraction_std": 0.02}
            for d in SIZES for c in (1.005, 1.05) for k in range(10)]
    fig = figtest.load("fig08_coordination").figure(pd.DataFrame(rows), 1.005)
    (ax,) = panels(fig)
    bars = [c for c in ax.containers if isinstance(c, ErrorbarContainer)]
    assert [b.get_label() for b in bars] == ["1000 µm", "100 µm", "5 µm"]
    for b, d in zip(bars, SIZES):
        x, y = xy(b.lines[0])
        assert x[np.argmax(y)] == round(CN[d]) and y.max() == 1.0  # the c = 1.005 block only
        assert all(col.get_zorder() > b.lines[0].get_zorder() for col in b.lines[2])
    assert ax.get_xlabel() == "coordination number (c = 1.005)"
    assert ax.get_legend().get_title().get_text() == "error bars: ± 1 std over 3 seeds"


def eq10_fits(status_at_105="fitted"):
    return pd.DataFrame([
        {"c": 1.005, "status": status_at_105, "N0": 2.2, "m": 100.0, "n": 36.0},
        {"c": 1.05, "status": "not fitted: too few points (2 of 3 needed)", "N0": math.nan,
         "m": math.nan, "n": math.nan}])


def test_fig09_points_fits_within_the_data_and_table_ii():
    fig = figtest.load("fig09_coordination_vs_porosity").figure(
        summary_by_size(), eq10_fits(), EQ10, TABLE2)
    (ax,) = panels(fig)
    labels = legend_texts(ax)
    assert labels == ["c = 1.005", "c = 1.05", "paper, Table II (c = 1.005)",
                      "paper's Eq. 10, c = 1.005"]
    table2 = [ln for ln in lines(ax) if ln.get_marker() == "s"]
    assert len(table2) == 1
    np.testing.assert_allclose(xy(table2[0])[0], TABLE2["porosity"])
    np.testing.assert_allclose(xy(table2[0])[1], TABLE2["coordination_mean"])
    curves_ = [ln for ln in lines(ax) if ln.get_linestyle() in ("-", "--") and len(ln.get_xdata()) > 50]
    ours, papers = [ln for ln in curves_ if ln.get_linestyle() == "-"], \
        [ln for ln in curves_ if ln.get_linestyle() == "--"]
    assert len(ours) == 1 and len(papers) == 1  # no fit at c = 1.05
    x = xy(ours[0])[0]
    assert x.min() == pytest.approx(min(EPS.values())) and x.max() == pytest.approx(max(EPS.values()))
    x = xy(papers[0])[0]
    assert x.min() == pytest.approx(TABLE2["porosity"].min())
    assert x.max() == pytest.approx(TABLE2["porosity"].max())
    # Why c = 1.05 has no fit: a note in the panel, not a legend entry without a line.
    assert any("no Eq. 10 fit at c = 1.05: too few points" in t for t in texts(ax))
    figtest.legend_handles_have_samples(ax.get_legend())
    assert "error bars: ± 1 std over 3 seeds" in ax.get_legend().get_title().get_text()


def force_ratio_pdf():
    rows = [{"d_um": d, "quantity": q, "log10_chi": x, "n_seeds": 3,
             "pdf_mean": float(abs(x - math.log10(CHI[d])) < 0.5), "pdf_std": 0.0}
            for d in SIZES for q in ("chi_v", "chi_v_prime", "chi_c", "chi_c_prime")
            for x in np.arange(-2, 6, 0.1)]
    return pd.DataFrame(rows)


@pytest.mark.parametrize("name,quantity", [("fig10_vdw_ratio_pdf", "chi_v"),
                                           ("fig11_contact_ratio_pdf", "chi_c")])
def test_fig10_fig11_one_panel_a_size_two_ratios(name, quantity):
    pdf = force_ratio_pdf()
    fig = figtest.load(name).figure(pdf)
    axes = panels(fig)
    assert [ax.get_title() for ax in axes] == ["(a) 1000 µm", "(b) 100 µm", "(c) 5 µm"]
    for ax, d in zip(axes, SIZES):
        assert [ln.get_linestyle() for ln in lines(ax)] == ["-", "--"]  # Eq. 11, Eq. 12
        part = pdf[(pdf["d_um"] == d) & (pdf["quantity"] == quantity)]
        np.testing.assert_allclose(xy(lines(ax)[0])[1], part["pdf_mean"])
    assert len(legend_texts(axes[0])) == 2


def eq13_fits():
    rows = []
    for q in ("chi_v", "chi_v_prime"):
        rows.append({"quantity": q, "beta_sign": "negative", "status": "fitted", "eps0": 0.39,
                     "alpha": -8.0, "beta": -0.26})
        rows.append({"quantity": q, "beta_sign": "positive",
                     "status": "not fitted: the optimiser ended on a flat line (it explains 0.0 %)",
                     "eps0": math.nan, "alpha": math.nan, "beta": math.nan})
    return pd.DataFrame(rows)


def test_fig12_force_ratio_axes_fits_within_the_data_every_legend_entry_a_sample():
    by_size = summary_by_size()
    fig = figtest.load("fig12_porosity_vs_force_ratio").figure(by_size, eq13_fits(), EQ13, "mean")
    left, right = panels(fig)
    assert left.get_xlabel() == r"force ratio $\chi_v$ (Eq. 11), mean over the sample"
    assert right.get_xlabel() == r"force ratio $\chi'_v$ (Eq. 12), mean over the sample"
    assert left.get_ylabel() == "porosity ε" and left.get_xscale() == "log"
    for ax, q, n_paper in ((left, "chi_v", 1), (right, "chi_v_prime", 2)):
        points = [c for c in ax.containers if isinstance(c, ErrorbarContainer)][0]
        np.testing.assert_allclose(xy(points.lines[0])[0], by_size[f"{q}_mean_mean"])
        np.testing.assert_allclose(xy(points.lines[0])[1], by_size["porosity_mean"])
        fit = line_labelled(ax, "our Eq. 13 fit, β < 0")
        assert xy(fit)[0].min() == pytest.approx(by_size[f"{q}_mean_mean"].min())
        assert xy(fit)[0].max() == pytest.approx(by_size[f"{q}_mean_mean"].max())
        assert len([t for t in legend_texts(ax) if t.startswith("paper's Eq. 13")]) == n_paper
        figtest.legend_handles_have_samples(ax.get_legend())
        assert any("no Eq. 13 fit with β > 0" in t for t in texts(ax))
        assert ax.get_legend().get_title().get_text() == "error bars: ± 1 std over 3 seeds"


def write_packing(path, positions, radius, length, snapshots, t_end):
    path.parent.mkdir(parents=True, exist_ok=True)
    with h5py.File(path, "w") as f:
        f["particles/position"] = positions
        f["particles/radius"] = np.full(len(positions), radius)
        f.create_group("box").attrs["length_x"] = length
        for k, (t, pos) in enumerate(snapshots):
            g = f.create_group(f"snapshots/{k:04d}")
            g["position"] = pos
            g["radius"] = np.full(len(pos), radius)
            g.attrs["time"] = t
        f.create_group("provenance").attrs["simulated_time_s"] = t_end


def test_fig02_names_the_run_times_every_panel_and_keys_the_shading(tmp_path):
    d = 5e-6
    final = np.array([[1, 1, 0.5], [3, 9, 0.5], [5, 5, 1.4], [8, 2, 2.3]]) * d
    start = final + [0, 0, 40 * d]
    packing = tmp_path / "runs/d_um~5/seed~2/packing.h5"
    write_packing(packing, final, d / 2, 10 * d, [(0.0, start), (0.06, final)], 0.1234)
    m = figtest.load("fig02_snapshots")
    frames, length = m.read_frames(packing)
    fig = m.figure(frames, length, *m.run_of(packing))
    axes = panels(fig)
    assert [ax.get_title() for ax in axes] == ["t = 0 s", "t = 0.06 s", "at rest, t = 0.123 s"]
    assert fig._suptitle.get_text() == "Settling of 5 µm spheres, seed 2, N = 4: side view"
    circles = axes[-1].collections[0]
    order = np.argsort(final[:, 1])  # drawn back to front
    np.testing.assert_allclose(circles.get_offsets(), final[order][:, [0, 2]] / d)
    np.testing.assert_allclose(circles.get_array(), final[order, 1] / (10 * d))
    bar = [ax for ax in fig.axes if ax.get_label() == "<colorbar>"]
    assert len(bar) == 1 and "depth y / box width" in bar[0].get_ylabel()
    assert axes[0].get_xlabel() == "x / d" and axes[0].get_ylabel() == "z / d"


def write_analysis(adir, surface_z_d, bonds):
    adir.mkdir(parents=True, exist_ok=True)
    pd.DataFrame([{"surface_z_d": surface_z_d, "floor_margin_d": 2.0, "surface_margin_d": 2.0}]) \
        .to_csv(adir / "summary.csv", index=False)
    pd.DataFrame(bonds, columns=["i", "j", "xi_d", "yi_d", "zi_d", "xj_d", "yj_d", "zj_d"]) \
        .to_csv(adir / "contact_network.csv", index=False)


def test_fig03_states_each_sample_spheres_radius_on_common_centred_axes(tmp_path):
    d = 1e-4
    runs = tmp_path / "runs"
    # 100 µm: bed 10 d high in a 10 d box: sphere from z = 2 to 8, R = 3 d about (5, 5, 5);
    # one pair written a box length away (x = 15.5: an unwrapped position), j beside it.
    write_analysis(runs / "d_um~100/seed~1/analysis", 10.0,
                   [[0, 1, 5.0, 5.0, 5.0, 6.0, 5.0, 5.0], [2, 3, 15.5, 5.0, 5.0, 16.5, 5.0, 5.0]])
    # 1000 µm: a thin bed (surface 4.6 d): R = 0.3 d, no pair in it.
    write_analysis(runs / "d_um~1000/seed~1/analysis", 4.6, [])
    for size in ("100", "1000"):
        write_packing(runs / f"d_um~{size}/seed~1/packing.h5", np.zeros((2, 3)), d / 2, 10 * d, [], 0.1)
    m = figtest.load("fig03_contact_network")
    data = [m.read_panel(runs / f"d_um~{s}/seed~1/analysis", runs / f"d_um~{s}/seed~1/packing.h5")
            for s in ("1000", "100")]
    assert [p["radius"] for p in data] == pytest.approx([0.3, 3.0])
    np.testing.assert_allclose(data[1]["bonds"], [[[0, 0, 0], [1, 0, 0]], [[0.5, 0, 0], [1.5, 0, 0]]])
    fig = m.figure(data)
    coarse, fine = fig.axes
    assert texts(coarse) == ["1000 µm: the sample sphere\n(R = 0.3 d) holds no contact pair"]
    assert fine.get_title() == "100 µm: sphere R = 3.0 d, 2 contacts"
    assert fine.get_xlim() == fine.get_ylim() == fine.get_zlim() == (-3.0, 3.0)
    bonds = [ln for ln in fine.get_lines() if ln.get_color() == "k"]
    assert len(bonds) == 2
    assert (fine.get_xlabel(), fine.get_ylabel(), fine.get_zlabel()) == ("x / d", "y / d", "z / d")
    assert "central sample sphere" in fig._suptitle.get_text()
