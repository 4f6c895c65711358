"""The studies of swept keys end to end with the fake tools: a small force-ratio study (a size
route, a Hamaker route and a density route at 100 µm) gets its figure, its collapse table and
its report section, and the report's runs table names the swept keys' values."""
import subprocess

import pandas as pd
import pytest
import yaml

import fake_tools

SNAKEMAKE = "/usr/bin/snakemake"
HAMAKER, DENSITY = "material.hamaker_j", "material.density_kg_m3"

FORCE_RATIO = {
    "name": "ratio_small", "description": "test only: the force-ratio study's three routes, small",
    "scene": "scenes/paper.yaml",
    "grid": {"diameters_um": [1000, 100, 10], "seeds": [1, 2], "sweep": [
        {HAMAKER: [6.5e-20], DENSITY: [2500]},
        {"diameters_um": [100], HAMAKER: [6.5e-21, 6.5e-19], DENSITY: [2500]},
        {"diameters_um": [100], HAMAKER: [6.5e-20], DENSITY: [625, 10000]}]},
    "overrides": {"particles.count": 64},
    "figures": {"wanted": ["fig_force_ratio"]},
    "reference": {"checks": []},
}


@pytest.fixture(scope="module")
def force_ratio_run(tmp_path_factory, request):
    dest = fake_tools.copy_workflow(request.config.rootpath, tmp_path_factory.mktemp("repo"))
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    (dest / "studies/ratio_small.yaml").write_text(yaml.safe_dump(FORCE_RATIO, sort_keys=False))
    r = subprocess.run([SNAKEMAKE, "--cores", "2", "--config", f"packsim={packsim}",
                        f"packstat={packstat}", "study=studies/ratio_small.yaml"], cwd=dest,
                       capture_output=True, text=True)
    return dest, r


def test_the_force_ratio_study_gets_its_figure_table_and_section(force_ratio_run):
    dest, r = force_ratio_run
    assert r.returncode == 0, r.stdout + r.stderr
    results = dest / "results/ratio_small"
    assert (results / "figures/fig_force_ratio.png").is_file()
    collapse = pd.read_csv(results / "force_ratio/collapse.csv")
    # Four points off the size route at 100 µm, each against both ratios.
    assert len(collapse) == 8 and set(collapse["route"]) == {"Hamaker constant", "density"}
    assert set(collapse["d_um"]) == {100}
    report = (dest / "paper/generated/ratio_small/report.md").read_text()
    section = report.split("## Force ratio: do the routes of size, Hamaker constant and density collapse?")[1]
    section = section.split("\n## ")[0]
    assert "### Against χ_v (Eq. 11)" in section and "Verdict (χ_v (Eq. 11)): ε: " in section
    assert "| Hamaker constant | 100 | Hamaker constant 6.5e-21 J (× 0.1) |" in section
    assert "](figures/fig_force_ratio.png)" in section
    figures = report.split("## Figures")[1].split("\n## ")[0]
    assert "fig_force_ratio.png" not in figures  # shown once, with its section
    assert "Every figure of this study is shown with its section above." in figures


def test_the_runs_table_names_the_swept_values(force_ratio_run):
    dest, r = force_ratio_run
    assert r.returncode == 0, r.stdout + r.stderr
    report = (dest / "paper/generated/ratio_small/report.md").read_text()
    runs = report.split("Runs:\n\n")[1].split("\n\n")[0].split("\n")
    assert runs[0].startswith(f"| `{HAMAKER}` | `{DENSITY}` | d (µm) | seed | stop reason |")
    assert len(runs) == 2 + 2 * (3 + 4)
    assert any(row.startswith("| 6.5e-21 | 2500 | 100 | 1 |") for row in runs)
    assert any(row.startswith("| 6.5e-20 | 625 | 100 | 2 |") for row in runs)
