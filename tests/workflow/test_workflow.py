"""The whole workflow on a copy of the repository, with the fake tools (tests/workflow/fake_tools.py):
lint, a run, a second run that does nothing, and a check that fails honestly on a breach."""
import shutil
import subprocess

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
    for item in ("Snakefile", "workflow", "figures", "paper", "scenes", "studies"):
        src = root / item
        (shutil.copytree if src.is_dir() else shutil.copy2)(src, dest / item)
    shutil.rmtree(dest / "paper" / "generated", ignore_errors=True)
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    return dest, [f"packsim={packsim}", f"packstat={packstat}"]


def snakemake(repo, *args, study=None):
    dest, tools = repo
    extra = [f"study={study}"] if study else []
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
    assert "agrees within tolerance" in report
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
    assert "DISAGREES" in (dest / "paper/generated/strict/report.md").read_text()
    assert not (dest / "results/strict/check/passed.txt").exists()
