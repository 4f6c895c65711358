"""The force-ratio study's figure (figures/fig_force_ratio.py) from a synthetic aggregate: the
size route, a Hamaker-constant route at 10 and 100 µm and a density route at 100 µm, each on the
paper's Fig. 12 axes with its own colour, starting from the size route's run it varies."""
import numpy as np
import pandas as pd
from matplotlib.container import ErrorbarContainer

import figtest

HAMAKER, DENSITY = "material.hamaker_j", "material.density_kg_m3"
BASE = {HAMAKER: 6.5e-20, DENSITY: 2500.0}
EQ13 = pd.read_csv(figtest.ROOT / "paper/reference/eq13.csv")


def row(d_um, hamaker=6.5e-20, density=2500.0, n_seeds=3):
    # χ_v ∝ H_a / (ρ d²) (Eq. 8 at contact over the weight); a made-up porosity rising with it.
    chi = 2.1e5 * (hamaker / 6.5e-20) * (2500.0 / density) / d_um ** 2
    eps = 0.38 + 0.45 * (1 - np.exp(-chi / 1e4))
    return {HAMAKER: hamaker, DENSITY: density, "d_um": d_um, "n_seeds": n_seeds,
            "porosity_mean": eps, "porosity_std": 0.004,
            "chi_v_mean_mean": chi, "chi_v_mean_std": 0.05 * chi,
            "chi_v_prime_mean_mean": 3 * chi, "chi_v_prime_mean_std": 0.15 * chi}


def table():
    rows = [row(d) for d in (1000, 100, 10, 1)]
    rows += [row(d, hamaker=6.5e-20 * f) for d in (100, 10) for f in (0.1, 10)]
    rows += [row(100, density=2500.0 * f) for f in (0.25, 4)]
    return pd.DataFrame(rows)


def series(ax):
    return {c.get_label(): c for c in ax.containers if isinstance(c, ErrorbarContainer)}


def test_every_route_is_a_series_on_the_fig12_axes():
    t = table()
    fig = figtest.load("fig_force_ratio").figure(t, EQ13, "mean", BASE)
    left, right = figtest.panels(fig)
    assert left.get_xlabel() == r"force ratio $\chi_v$ (Eq. 11), mean over the sample"
    assert right.get_xlabel() == r"force ratio $\chi'_v$ (Eq. 12), mean over the sample"
    assert left.get_ylabel() == "porosity ε" and left.get_xscale() == "log"
    for ax, col in ((left, "chi_v_mean_mean"), (right, "chi_v_prime_mean_mean")):
        s = series(ax)
        assert sorted(s) == ["Hamaker constant, 10 µm", "Hamaker constant, 100 µm",
                             "density, 100 µm", "size"]
        x, y = figtest.xy(s["size"].lines[0])
        base = t[(t[HAMAKER] == 6.5e-20) & (t[DENSITY] == 2500.0)].sort_values(col)
        np.testing.assert_allclose(x, base[col])
        np.testing.assert_allclose(y, base["porosity_mean"])
        # The Hamaker route at 10 µm: × 0.1, the Table II run, × 10, in order of the ratio.
        x, _ = figtest.xy(s["Hamaker constant, 10 µm"].lines[0])
        at10 = t[(t["d_um"] == 10) & (t[DENSITY] == 2500.0)].sort_values(col)
        np.testing.assert_allclose(x, at10[col])
        assert len(x) == 3
        colours = {k: v.lines[0].get_color() for k, v in s.items()}
        assert colours["Hamaker constant, 10 µm"] == colours["Hamaker constant, 100 µm"]
        assert len({colours["size"], colours["density, 100 µm"], colours["Hamaker constant, 10 µm"]}) == 3
        assert s["Hamaker constant, 10 µm"].lines[0].get_marker() != \
            s["Hamaker constant, 100 µm"].lines[0].get_marker()
        paper = [ln for ln in ax.get_lines() if ln.get_label().startswith("paper's Eq. 13")]
        assert len(paper) == len(EQ13[EQ13["quantity"] == ("chi_v" if ax is left else "chi_v_prime")])
    legend = right.get_legend()
    assert legend.get_title().get_text() == "route (error bars: ± 1 std over 3 seeds)"
    assert [t.get_text() for t in legend.get_texts()] == [
        "size", "Hamaker constant, 100 µm", "Hamaker constant, 10 µm", "density, 100 µm",
        *[f"paper's Eq. 13, β = {b:g}" for b in EQ13["beta"][:2]], "paper's Eq. 13, β = -0.2916 (sign repaired)"]
    figtest.legend_handles_have_samples(legend)


def test_routes_by_the_keys_held_away_from_the_scene():
    m = figtest.load("fig_force_ratio")
    t = pd.DataFrame([row(10), row(10, hamaker=6.5e-21), row(10, density=625.0),
                      row(10, hamaker=6.5e-21, density=625.0)])
    assert list(m.routes(t, BASE)) == ["size", "Hamaker constant", "density",
                                       "Hamaker constant and density"]
    assert list(m.routes(t.drop(columns=[DENSITY]).iloc[:2], BASE)) == ["size", "Hamaker constant"]


def test_a_table_without_force_ratios_says_so():
    t = table().drop(columns=[c for c in table() if c.startswith("chi_")])
    fig = figtest.load("fig_force_ratio").figure(t, EQ13, "mean", BASE)
    for ax in figtest.panels(fig):
        assert any(text.startswith("no ") for text in figtest.texts(ax))
        assert not series(ax)


def test_main_takes_the_size_routes_material_from_the_scene_and_the_overrides(tmp_path):
    import yaml
    from types import SimpleNamespace
    scene = tmp_path / "scene.yaml"
    scene.write_text(yaml.safe_dump({"material": {"hamaker_j": 6.5e-20, "density_kg_m3": 1000.0}}))
    csv = tmp_path / "table.csv"
    t = table()
    t[DENSITY] = t[DENSITY].replace(2500.0, 1000.0)
    t.to_csv(csv, index=False)
    smk = SimpleNamespace(input=SimpleNamespace(table=str(csv), scene=str(scene),
                                                paper=str(figtest.ROOT / "paper/reference/eq13.csv")),
                          params=SimpleNamespace(settings={"statistic": "mean"}),
                          output=[str(tmp_path / "fig.png")], log=[str(tmp_path / "fig.log")])
    import sys
    stderr = sys.stderr
    try:
        figtest.load("fig_force_ratio").main(smk)
    finally:
        sys.stderr.close()
        sys.stderr = stderr
    assert (tmp_path / "fig.png").stat().st_size > 5000
    m = figtest.load("fig_force_ratio")
    assert m.routes(t.iloc[:4], {HAMAKER: 6.5e-20, DENSITY: 1000.0}).eq("size").all()
    # the study's material, not the paper's, is the size route
    assert not m.routes(t.iloc[:4], BASE).eq("size").any()
