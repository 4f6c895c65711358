"""The whole workflow on a copy of the repository, with the fake tools (tests/workflow/fake_tools.py):
lint, a run, a second run that does nothing, and a check that fails honestly on a breach."""
import subprocess

import h5py
import pandas as pd
import pytest
import yaml

import fake_tools

SNAKEMAKE = "/usr/bin/snakemake"


@pytest.fixture(scope="module")
def repo(tmp_path_factory, request):
    root = request.config.rootpath
    while not (root / "Snakefile").is_file():
        root = root.parent
    dest = tmp_path_factory.mktemp("repo")
    fake_tools.copy_workflow(root, dest)
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    return dest, [f"packsim={packsim}", f"packstat={packstat}"]


def snakemake(repo, *args, study="studies/quick.yaml"):
    dest, tools = repo
    extra = [f"study={study}"]
    return subprocess.run([SNAKEMAKE, "--cores", "2", *args, "--config", *tools, *extra],
                          cwd=dest, capture_output=True, text=True)


def test_lint(repo):
    r = subprocess.run([SNAKEMAKE, "--lint"], cwd=repo[0], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Congratulations" in r.stdout + r.stderr


def test_quick_study_runs_and_reruns_nothing(repo):
    r = snakemake(repo)
    assert r.returncode == 0, r.stdout + r.stderr
    dest = repo[0]
    assert "Reference check PASSED" in r.stdout
    for name in ("fig02_snapshots", "fig04_porosity_vs_size", "fig12_porosity_vs_force_ratio"):
        assert (dest / f"results/quick/figures/{name}.png").stat().st_size > 1000
        assert (dest / f"results/quick/figures/{name}.pdf").is_file()
    assert (dest / "results/quick/benchmarks/runs/d_um~1000/seed~1/simulate.tsv").is_file()
    assert (dest / "results/quick/logs/runs/d_um~100/seed~1/analyse.log").is_file()
    report = (dest / "paper/generated/quick/report.md").read_text()
    assert "{{" not in report and "fake" in report  # provenance quoted from the packing files
    assert report.count("The reference check PASSED") == 1 and "FAILED" not in report
    again = snakemake(repo, "-n")
    assert again.returncode == 0
    assert "Nothing to be done" in again.stdout + again.stderr


def test_breach_fails_the_workflow_but_leaves_the_report(repo):
    dest, _ = repo
    study = yaml.safe_load((dest / "studies/quick.yaml").read_text())
    study["name"] = "strict"
    study["reference"]["checks"][0]["tolerance"] = {
        "abs": 1e-6, "source": "test only: a tolerance far below the synthetic data's noise"}
    (dest / "studies/strict.yaml").write_text(yaml.safe_dump(study))
    r = snakemake(repo, study="studies/strict.yaml")
    assert r.returncode != 0
    assert "Reference check FAILED" in r.stdout
    table = pd.read_csv(dest / "results/strict/check/check.csv")
    assert (table["verdict"] == "FAIL").any()
    assert "The reference check FAILED" in (dest / "paper/generated/strict/report.md").read_text()
    assert not (dest / "results/strict/check/passed.txt").exists()


def test_study_at_sizes_without_reference_passes(repo):
    """3 and 500 µm are not in Table II: the check lists them and passes (issue: it failed
    over an empty table); with reference.require_all it fails and says why."""
    dest, _ = repo
    study = yaml.safe_load((dest / "studies/quick.yaml").read_text())
    study.update(name="offgrid", grid={"diameters_um": [500, 3], "seeds": [1]},
                 overrides_by_size=[])
    study["figures"] = {"snapshots": {"d_um": 500, "seed": 1},
                        "contact_network": {"diameters_um": [500, 3], "seed": 1}}
    for check in study["reference"]["checks"]:
        check.pop("known_disagreements", None)
    (dest / "studies/offgrid.yaml").write_text(yaml.safe_dump(study))
    r = snakemake(repo, study="studies/offgrid.yaml")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Reference check PASSED" in r.stdout
    for d in (3, 500):
        assert f"{d} µm: no reference at this size" in r.stdout
    study.update(name="offgrid_strict")
    study["figures"]["wanted"] = ["fig04_porosity_vs_size"]  # the check is what is tested
    study["reference"]["require_all"] = True
    (dest / "studies/offgrid_strict.yaml").write_text(yaml.safe_dump(study))
    r = snakemake(repo, study="studies/offgrid_strict.yaml")
    assert r.returncode != 0
    assert "Reference check FAILED" in r.stdout and "require_all" in r.stdout
    assert not (dest / "results/offgrid_strict/check/passed.txt").exists()


def test_tradeoff_study_runs_variants_and_reports_them(repo):
    dest, _ = repo
    r = snakemake(repo, study="studies/tradeoff_ci.yaml")
    assert r.returncode == 0, r.stdout + r.stderr
    runs = dest / "results/tradeoff_ci/runs"
    assert (runs / "variant~implicit_sf0.2/d_um~100/seed~1/packing.h5").is_file()
    assert (runs / "variant~explicit_sf0.2/d_um~1000/seed~1/analysis/summary.csv").is_file()
    assert not (runs / "variant~explicit_sf0.2/d_um~100").exists()   # left out, with its note
    assert not (runs / "d_um~100").exists()                          # variants only
    assert (dest / "results/tradeoff_ci/logs/runs/variant~implicit/d_um~100/seed~1/simulate.log").is_file()
    assert (dest / "results/tradeoff_ci/benchmarks/runs/variant~explicit/d_um~1000/seed~1/simulate.tsv").is_file()
    # the packing's scene records the variant's settings
    with h5py.File(runs / "variant~implicit_sf0.2/d_um~100/seed~1/packing.h5", "r") as f:
        scene = yaml.safe_load(f["scene"].attrs["resolved"])
    assert scene["integrator"]["scheme"] == "implicit_dashpot"
    assert scene["time_step"]["safety_factor"] == 0.2 and scene["particles"]["count"] == 256
    table = pd.read_csv(dest / "results/tradeoff_ci/tradeoff/tradeoff.csv")
    assert set(table["variant"]) == {"explicit", "explicit_sf0.2", "implicit", "implicit_sf0.2",
                                     "cutoff_tol1e-2", "skin0.4", "end_tol1e-2", "n512"}
    assert set(table.loc[table["variant"] == "explicit", "status"]) == {"reference"}
    assert table.loc[(table["variant"] == "explicit_sf0.2") & (table["d_um"] == 100), "status"].item() == "left out at this size"
    # Table II and the aggregate come from the reference variant only
    agg = pd.read_csv(dest / "results/tradeoff_ci/aggregate/runs.csv")
    assert len(agg) == 2
    assert (dest / "results/tradeoff_ci/figures/fig_tradeoff.png").stat().st_size > 1000
    assert (dest / "results/tradeoff_ci/figures/fig_tradeoff.pdf").is_file()
    report = (dest / "paper/generated/tradeoff_ci/report.md").read_text()
    assert "## Speed against accuracy" in report and "Recommended settings" in report
    assert "figures/fig_tradeoff.png" in report and "{{" not in report
    assert not (dest / "results/tradeoff_ci/check/passed.txt").exists()  # it checks nothing
    again = snakemake(repo, "-n", study="studies/tradeoff_ci.yaml")
    assert "Nothing to be done" in again.stdout + again.stderr


def test_report_without_variants_has_no_tradeoff_section(repo):
    dest, _ = repo
    r = snakemake(repo)  # the quick study (already run above, or now)
    assert r.returncode == 0, r.stdout + r.stderr
    report = (dest / "paper/generated/quick/report.md").read_text()
    assert "Speed against accuracy" not in report and "{{" not in report
    assert not (dest / "results/quick/tradeoff").exists()
