"""The finite-size study's report section (finitesizelib) on a synthetic runs table: routes,
column heights, standard errors (one seed: the reference's std scaled by √(N_ref/N)), the
verdicts against the bound (converged, beyond, unresolved), the converged answer's N along a
route and the wall-time ratios."""
import math

import numpy as np
import pandas as pd
import pytest

import finitesizelib as fsl

WIDTH, COUNT = fsl.WIDTH, fsl.COUNT
SCENE = {"1000": {WIDTH: 10.0, COUNT: 1024, "initial.porosity": 0.94},
         "20": {WIDTH: 10.0, COUNT: 1024, "initial.porosity": 0.94},
         "2": {WIDTH: 10.0, COUNT: 1024, "initial.porosity": 0.94}}
SPREAD = np.array([-1.0, 1.0, -0.5, 0.5])    # seed offsets (times a size's std scale)


def runs(shift_4096=(0.0, 0.0), shift_16384=(0.0, 0.0)):
    """Per size: (10 d, 1024) × 4 seeds, (20 d, 4096) × 2, (40 d, 16384) × 1, (10 d, 2048) × 2.
    1000 µm: tiny spread, every N within the bound; 2 µm: the width route moves ε by 0.03;
    20 µm: a spread so large that nothing can be told."""
    rows = []
    sizes = {1000: (0.38, 5.8, 0.002, 0.01, 25.0), 2: (0.78, 2.5, 0.002, 0.01, 100.0),
             20: (0.55, 4.8, 0.02, 0.2, 45.0)}
    for d, (eps, cn, s_eps, s_cn, wall) in sizes.items():
        move = 0.03 if d == 2 else 0.0
        for width, count, seeds, shift, cost in (
                (10.0, 1024, 4, (0.0, 0.0), 1.0), (20.0, 4096, 2, (move + shift_4096[0], shift_4096[1]), 4.4),
                (40.0, 16384, 1, (move + shift_16384[0], shift_16384[1]), 23.2), (10.0, 2048, 2, (0.0, 0.0), 2.8)):
            for k in range(seeds):
                off = SPREAD[k] if seeds > 1 else 0.0
                rows.append({WIDTH: width, COUNT: count, "d_um": float(d), "seed": k + 1,
                             "porosity": eps + shift[0] + off * s_eps,
                             "coordination_mean": cn + shift[1] + off * s_cn,
                             "n_sample": 0.5 * count, "surface_z_d": 9.0 * count / width ** 2 * 100 / 1024,
                             "prov_wall_time_s": wall * cost + k, "prov_steps": 1000 * cost})
    return pd.DataFrame(rows)


def row(result, d, n):
    return result[(result["d_um"] == d) & (result["n_particles"] == n)].iloc[0]


def test_routes_heights_and_standard_errors():
    result = fsl.compare(runs(), SCENE)
    assert len(result) == 3 * 4
    assert list(result[result["d_um"] == 1000]["route"]) == ["reference", "height", "width", "width"]
    ref = row(result, 1000, 1024)
    assert ref["column_height_d"] == pytest.approx(1024 * math.pi / 6 / (0.06 * 100))
    assert row(result, 1000, 2048)["column_height_d"] == pytest.approx(2 * ref["column_height_d"])
    assert row(result, 1000, 4096)["column_height_d"] == pytest.approx(ref["column_height_d"])
    std = np.std(0.38 + SPREAD * 0.002, ddof=1)
    assert ref["porosity_std"] == pytest.approx(std)
    assert ref["porosity_err"] == pytest.approx(std / 2) and ref["porosity_err_source"] == "seeds"
    two = row(result, 1000, 2048)
    assert two["porosity_err"] == pytest.approx(np.std([-0.002, 0.002], ddof=1) / math.sqrt(2))
    # One seed: no spread of its own; the reference's std scaled by √(1024/16384).
    one = row(result, 1000, 16384)
    assert math.isnan(one["porosity_std"]) and one["porosity_err_source"] == "scaled"
    assert one["porosity_err"] == pytest.approx(std / 4)
    assert one["coordination_mean_err"] == pytest.approx(np.std(SPREAD * 0.01, ddof=1) / 4)
    assert one["porosity_diff_err"] == pytest.approx(math.hypot(std / 4, std / 2))


def test_verdicts_against_the_bound():
    result = fsl.compare(runs(), SCENE)
    assert set(result[(result["d_um"] == 1000) & (result["route"] != "reference")]["verdict"]) == {fsl.CONVERGED}
    moved = row(result, 2, 4096)
    assert moved["porosity_diff"] == pytest.approx(0.03)
    assert moved["porosity_verdict"] == fsl.BEYOND and moved["verdict"] == fsl.BEYOND
    assert moved["coordination_mean_verdict"] == fsl.CONVERGED
    assert row(result, 2, 2048)["verdict"] == fsl.CONVERGED
    # 20 µm: no difference at all, but an error too large to place it inside the bound.
    assert set(result[(result["d_um"] == 20) & (result["route"] != "reference")]["verdict"]) == {fsl.UNRESOLVED}
    summary = fsl.route_summary(result)
    assert fsl.size_verdict(summary, 1000) == fsl.CONVERGED
    assert fsl.size_verdict(summary, 2) == fsl.BEYOND
    assert fsl.size_verdict(summary, 20) == fsl.UNRESOLVED


@pytest.mark.parametrize("diff, err, verdict", [
    (0.0, 0.004, fsl.CONVERGED), (0.005, 0.0025, fsl.CONVERGED), (0.005, 0.0026, fsl.UNRESOLVED),
    (-0.02, 0.004, fsl.BEYOND), (0.02, 0.005, fsl.UNRESOLVED), (0.01, math.nan, fsl.UNRESOLVED),
])
def test_one_difference_with_two_errors_either_side(diff, err, verdict):
    assert fsl.measure_verdict(diff, err, 0.01) == verdict


def test_the_converged_answer_along_a_route_and_its_cost():
    # 2 µm: 4096 and 16384 both moved by 0.03 from 1024, so 16384 agrees with 4096.
    summary = fsl.route_summary(fsl.compare(runs(), SCENE))
    width = summary[(summary["d_um"] == 2) & (summary["route"] == "width")].iloc[0]
    assert width["n_max"] == 16384 and width["verdict"] == fsl.BEYOND
    assert width["converged_n"] == 4096
    assert width["converged_wall_time_s"] == pytest.approx(100 * 4.4 + 0.5)
    assert width["converged_wall_time_ratio"] == pytest.approx((440 + 0.5) / 101.5)
    assert summary[(summary["d_um"] == 1000) & (summary["route"] == "width")].iloc[0]["converged_n"] == 1024
    # 16384 moves again from 4096: nothing shown converged on the width route.
    summary = fsl.route_summary(fsl.compare(runs(shift_16384=(0.03, 0.0)), SCENE))
    width = summary[(summary["d_um"] == 2) & (summary["route"] == "width")].iloc[0]
    assert width["converged_n"] is None or math.isnan(width["converged_n"])
    assert width["n_max_wall_time_ratio"] == pytest.approx(100 * 23.2 / 101.5)


def test_the_wall_time_ratio_to_the_reference():
    result = fsl.compare(runs(), SCENE)
    assert row(result, 1000, 1024)["wall_time_s"] == pytest.approx(25 + 1.5)
    assert row(result, 1000, 2048)["wall_time_ratio"] == pytest.approx((25 * 2.8 + 0.5) / 26.5)
    assert row(result, 1000, 4096)["steps_ratio"] == pytest.approx(4.4)


def test_the_report_states_each_size_and_marks_scaled_errors():
    text = fsl.report(fsl.compare(runs(), SCENE))
    assert "- 1000 µm, N = 1024 against larger N: **converged within the bound**." in text
    assert "The converged answer costs the N = 1024 run: 26.5 s of wall time a run." in text
    assert "- 2 µm, N = 1024 against larger N: **moves beyond the bound**." in text
    assert "Width route to N = 16384: moves beyond the bound; Δε = 0.030 ± 0.001 (29 σ)" in text
    assert "converged from N = 4096 on, 441 s a run (4.34 × the N = 1024 run)" in text
    assert "Height route to N = 2048: converged within the bound;" in text
    assert "- 20 µm, N = 1024 against larger N: **unresolved (error too large to tell)**." in text
    assert "not shown converged up to N = 16384, so a converged answer there costs more than 1044 s" in text
    assert "0.3800 ± 0.0005 *" in text  # the one-seed point's scaled error, marked
    assert "With two seeds at some points" in text


def test_a_study_without_the_swept_width_reads_it_from_the_scene():
    r = runs().drop(columns=[WIDTH])
    r = r[r[COUNT].isin([1024, 2048])]
    result = fsl.compare(r, SCENE)
    assert set(result["route"]) == {"reference", "height"} and (result["box_width_d"] == 10).all()


def test_a_size_with_one_point_compares_nothing():
    r = runs()
    result = fsl.compare(r[(r[COUNT] == 1024) | (r["d_um"] != 20)], SCENE)
    assert "- 20 µm: only N = 1024 was run; nothing to compare." in fsl.report(result)


SMALL = {
    "name": "finite_small", "description": "test only: a width and a height route, small",
    "scene": "scenes/paper.yaml",
    "grid": {"diameters_um": [1000, 100], "seeds": [1, 2, 3], "sweep": [
        {WIDTH: [5], COUNT: [64]},
        {WIDTH: [10], COUNT: [256], "seeds": [1, 2]},
        {"diameters_um": [1000], WIDTH: [5], COUNT: [128], "seeds": [1]}]},
    "figures": {"wanted": ["fig_finite_size"]},
    "reference": {"checks": []},
}


def test_a_width_and_a_height_route_get_their_figure_and_section_end_to_end(tmp_path, request):
    import subprocess

    import yaml

    import fake_tools
    dest = fake_tools.copy_workflow(request.config.rootpath, tmp_path / "repo")
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    (dest / "studies/finite_small.yaml").write_text(yaml.safe_dump(SMALL, sort_keys=False))
    r = subprocess.run(["/usr/bin/snakemake", "--cores", "2", "--config", f"packsim={packsim}",
                        f"packstat={packstat}", "study=studies/finite_small.yaml"], cwd=dest,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    results = dest / "results/finite_small"
    assert len(list(results.glob("runs/*/*/d_um~*/seed~*/packing.h5"))) == 2 * (3 + 2) + 1
    assert (results / "figures/fig_finite_size.png").is_file()
    table = pd.read_csv(results / "finite_size/finite_size.csv")
    assert len(table) == 5
    big = table[table["n_particles"] == 256].iloc[0]
    assert big["route"] == "width" and big["n_seeds"] == 2 and big["box_width_d"] == 10
    tall = table[table["n_particles"] == 128].iloc[0]
    assert tall["route"] == "height" and tall["n_seeds"] == 1 and tall["porosity_err_source"] == "scaled"
    assert tall["column_height_d"] == pytest.approx(128 * math.pi / 6 / (0.06 * 25))
    report = (dest / "paper/generated/finite_small/report.md").read_text()
    section = report.split("## Finite size: is Table II converged in the number of particles")[1]
    section = section.split("\n## ")[0]
    assert "- 1000 µm, N = 64 against larger N: **" in section and "- 100 µm, N = 64" in section
    assert "| 1000 | height | 128 | 5 |" in section
    assert "](figures/fig_finite_size.png)" in section


def test_the_study_runs_fewer_seeds_at_the_dearer_points(root, schema):
    import studylib
    study = studylib.load_study(root / "studies/finite_size.yaml", schema, root=root)
    seeds = {}
    for _, point, d, s in studylib.runs(study):
        seeds.setdefault((d, dict(point)[WIDTH], dict(point)[COUNT]), []).append(s)
    for d in ("2", "20", "100", "1000"):
        assert seeds[(d, 10, 1024)] == ["1", "2", "3", "4"]
        two = ["1"] if d == "2" else ["1", "2"]
        assert seeds[(d, 20, 4096)] == two and seeds[(d, 10, 2048)] == two
    assert {k: v for k, v in seeds.items() if k[2] == 16384} == {("100", 40, 16384): ["1"],
                                                                 ("1000", 40, 16384): ["1"]}
    assert sum(map(len, seeds.values())) == 32
