"""What a new user types first, in a copy of the repository with nothing built: a dry run
works, and a plain `snakemake` is the full reproduction (studies/table2_recommended.yaml)."""
import re
import subprocess

import pytest

import fake_tools
import studylib

SNAKEMAKE = "/usr/bin/snakemake"


@pytest.fixture(scope="module")
def clone(tmp_path_factory, request):
    root = request.config.rootpath
    while not (root / "Snakefile").is_file():
        root = root.parent
    dest = fake_tools.copy_workflow(root, tmp_path_factory.mktemp("clone"),
                                    extra=("engine", "analysis", "cmake", "profiles"))
    assert not (dest / "build").exists()
    return root, dest


def dry_run(dest, *args):
    return subprocess.run([SNAKEMAKE, "-n", "-c", "2", *args], cwd=dest, capture_output=True, text=True)


def test_dry_run_before_anything_is_built(clone):
    _, dest = clone
    r = dry_run(dest)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "build_packsim" in out and "build_packstat" in out
    assert "TBD" not in out


def test_the_default_target_is_the_full_reproduction(clone, root, schema):
    _, dest = clone
    r = dry_run(dest)
    study = studylib.load_study(root / "studies/table2_recommended.yaml", schema, root=root)
    runs = studylib.run_grid(study)
    out = r.stdout
    assert r.returncode == 0, out + r.stderr
    simulated = set(re.findall(r"results/(\w+)/runs/(d_um~[0-9.]+/seed~\d+)/packing\.h5", out))
    assert simulated == {("table2_recommended", studylib.run_subdir(d, s)) for _, d, s in runs}
    assert "paper/generated/table2_recommended/report.md" in out
    assert "results/table2_recommended/check/passed.txt" in out


def test_the_quick_study_is_asked_for_by_name(clone):
    _, dest = clone
    r = dry_run(dest, "--config", "study=studies/quick.yaml")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "results/quick/runs/d_um~100/seed~1/packing.h5" in r.stdout
    assert "table2_recommended" not in r.stdout
