"""The size-distribution study's report section (sizedistlib) on synthetic aggregates: each
width against the monosized packing with seed errors, N̄ per class, the sample's size
distribution beside the scene's; and end to end with the fake tools (a lognormal width sweep
gets its figure and section)."""
import math
import subprocess

import numpy as np
import pandas as pd
import pytest
import yaml

import fake_tools
import sizedistlib as sdl

SIGMA = "particles.lognormal.geometric_std"


def aggregate():
    rows = []
    for d, eps0, cn0 in ((5, 0.70, 3.0), (1000, 0.38, 6.0)):
        for sigma, shift in ((1.0, 0.0), (1.5, -0.01), (2.0, -0.03)):
            rows.append({SIGMA: sigma, "d_um": d, "n_seeds": 4, "porosity_mean": eps0 + shift,
                         "porosity_std": 0.004, "coordination_mean_mean": cn0 - 10 * shift,
                         "coordination_mean_std": 0.04})
    return pd.DataFrame(rows)


def classes():
    rows = [{SIGMA: 1.0, "d_um": d, "class": 0, "n_seeds": 4, "diameter_lo_d_mean": 1.0,
             "diameter_hi_d_mean": 1.0, "diameter_mean_d_mean": 1.0, "n_sample_mean": 700,
             "coordination_mean_mean": 3.0, "coordination_mean_std": 0.04} for d in (5, 1000)]
    for d in (5, 1000):
        for sigma in (1.5, 2.0):
            for k in range(5):
                rows.append({SIGMA: sigma, "d_um": d, "class": k, "n_seeds": 4,
                             "diameter_lo_d_mean": 0.3 + 0.3 * k, "diameter_hi_d_mean": 0.6 + 0.3 * k,
                             "diameter_mean_d_mean": 0.45 + 0.3 * k, "n_sample_mean": 140,
                             "coordination_mean_mean": 2.0 + k, "coordination_mean_std": 0.08})
    return pd.DataFrame(rows)


def distribution():
    rows = []
    for d in (5, 1000):
        for sigma in (1.0, 2.0):
            for pop in ("sample", "scene", "packing"):
                rows.append({SIGMA: sigma, "d_um": d, "population": pop, "n_seeds": 4,
                             "d50_d_mean": 1 / sigma ** 0.5, "geometric_std_mean": sigma,
                             "d_min_d_mean": 0.25, "d_max_d_mean": 4.0})
    return pd.DataFrame(rows)


def test_each_width_against_the_monosized_packing_with_seed_errors():
    result = sdl.against_monosized(aggregate())
    row = result[(result["d_um"] == 1000) & (result["geometric_std"] == 2.0)].iloc[0]
    assert row["porosity_diff"] == pytest.approx(-0.03)
    assert row["porosity_diff_err"] == pytest.approx(math.hypot(0.002, 0.002))
    assert row["porosity_z"] == pytest.approx(-0.03 / math.hypot(0.002, 0.002))
    assert row["coordination_mean_diff"] == pytest.approx(0.3)
    assert result[result["geometric_std"] == 1.0]["porosity_diff"].isna().all()


def test_classes_of_polydisperse_widths_only():
    per_class = sdl.classes_against_monosized(classes(), aggregate())
    assert len(per_class) == 2 * 2 * 5 and set(per_class["geometric_std"]) == {1.5, 2.0}
    smallest = per_class[(per_class["d_um"] == 5) & (per_class["geometric_std"] == 2.0)
                         & (per_class["class"] == 0)].iloc[0]
    assert smallest["coordination_mean_diff"] == pytest.approx(2.0 - 3.0)  # the monosized N̄ at 5 µm: 3.0
    assert smallest["coordination_mean_diff_err"] == pytest.approx(math.hypot(0.04, 0.02))


def test_the_section_states_the_numbers_and_shows_the_size_distributions():
    text = sdl.report(aggregate(), classes(), distribution())
    assert ("- 1000 µm: from σ_g = 1 to 2, ε 0.380 ± 0.002 → 0.350 ± 0.002 (Δ = -0.030 ± 0.003 "
            "(-11 σ)), N̄ 6 ± 0.02 → 6.30 ± 0.02 (Δ = 0.30 ± 0.03 (11 σ)); at σ_g = 2 the smallest "
            "class (D 0.3–0.6) has N̄ = 2 ± 0.04, the largest (D 1.5–1.8) 6 ± 0.04.") in text
    assert "| 5 | 1.5 | 4 | 0.690 ± 0.002 | -0.010 ± 0.003 (-3.5 σ) |" in text
    # The synthetic widths move both sizes alike: no difference beyond the coarse one's.
    assert ("- At σ_g = 2, the change from the monosized packing at a fine size minus that at "
            "1000 µm: ε at 5 µm 0 ± 0.004 (0 σ); N̄ at 5 µm 0 ± 0.04 (0 σ).") in text
    assert "| 5 | 2 | 0 | 0.3–0.6 | 0.45 | 140 | 2 ± 0.04 | -1 ± 0.04 (-22 σ) |" in text
    assert "degree of freedom" not in text  # four seeds
    psd = text.split("Particle-size distribution")[1]
    rows = [line for line in psd.split("\n") if line.startswith("| 5 | 2 |")]
    assert [r.split(" | ")[2] for r in rows] == ["scene", "packing", "sample"]


def test_a_study_without_a_monosized_width_says_so():
    agg = aggregate()
    text = sdl.statement(sdl.against_monosized(agg[agg[SIGMA] != 1.0]), pd.DataFrame())
    assert "5 µm: no width beside the monosized packing to compare." in text


WIDTHS = {
    "name": "widths_small", "description": "test only: a lognormal width sweep, small",
    "scene": "scenes/paper.yaml",
    "grid": {"diameters_um": [1000, 5], "seeds": [1, 2], "sweep": {SIGMA: [1.0, 1.5]}},
    "overrides": {"particles.count": 200, "particles.size_distribution": "lognormal",
                  "particles.lognormal.truncation_std": 2.0},
    "figures": {"wanted": ["fig_size_distribution"]},
    "reference": {"checks": []},
}


def test_a_width_sweep_gets_its_figure_and_section_end_to_end(tmp_path, request):
    dest = fake_tools.copy_workflow(request.config.rootpath, tmp_path / "repo")
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    (dest / "studies/widths_small.yaml").write_text(yaml.safe_dump(WIDTHS, sort_keys=False))
    r = subprocess.run(["/usr/bin/snakemake", "--cores", "2", "--config", f"packsim={packsim}",
                        f"packstat={packstat}", "study=studies/widths_small.yaml"], cwd=dest,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    results = dest / "results/widths_small"
    assert (results / "figures/fig_size_distribution.png").is_file()
    by = pd.read_csv(results / "aggregate/summary_by_size.csv")
    assert by[by[SIGMA] == 1.5]["coordination_mean_class_0_mean"].notna().all()
    assert by[by[SIGMA] == 1.0]["coordination_mean_class_0_mean"].isna().all()
    report = (dest / "paper/generated/widths_small/report.md").read_text()
    section = report.split("## Size distribution: what polydispersity does")[1].split("\n## ")[0]
    assert "- 1000 µm: from σ_g = 1 to 1.5, ε " in section and "- 5 µm: from σ_g = 1 to 1.5" in section
    assert "N̄ per size class" in section and "| 1000 | 1.5 | 4 |" in section
    assert "| 5 | 1.5 | scene |" in section and "| 5 | 1.5 | sample |" in section
    assert "](figures/fig_size_distribution.png)" in section


def test_a_fine_size_the_width_moves_more_than_the_coarse_one_is_told():
    agg = aggregate()
    at = (agg["d_um"] == 5) & (agg[SIGMA] == 2.0)
    agg.loc[at, "porosity_mean"] -= 0.02  # 5 µm: -0.05 from its monosized packing, 1000 µm: -0.03
    lines = sdl.fine_against_coarse(sdl.against_monosized(agg))
    assert "ε at 5 µm -0.020 ± 0.004 (-5 σ)" in lines[-1] and lines[-1].startswith("At σ_g = 2,")
