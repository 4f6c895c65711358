"""A study's scene overrides are checked by `packsim check` before any job, every bad key at
once (workflow/scripts/scenecheck.py; the real packsim where it is built, else the fake)."""
import subprocess
from pathlib import Path

import pytest
import yaml

import fake_tools
import scenecheck
import studylib

SNAKEMAKE = "/usr/bin/snakemake"
ROOT = Path(__file__).resolve().parents[2]


def bad_study(root, tmp_path):
    study = yaml.safe_load((root / "studies" / "quick.yaml").read_text())
    study["name"] = "badkeys"
    study["overrides"] = {"forces.dashpot_tension": "clip", "nosuch.section": 1,
                          "forces.no_such_key": 2}
    study["overrides_by_size"].append({"d_um": 100, "set": {"bogus.at_100": 3}})
    path = tmp_path / "badkeys.yaml"
    path.write_text(yaml.safe_dump(study))
    return path


def test_every_bad_key_is_named_with_its_sizes(tmp_path, root, schema):
    packsim, _ = fake_tools.install(tmp_path / "tools")
    study = studylib.load_study(bad_study(root, tmp_path), schema, root=root)
    errors = scenecheck.study_errors(str(packsim), study, root)
    assert "--set nosuch.section: unknown key (at 1000 µm, 100 µm)" in errors
    assert "--set bogus.at_100: unknown key (at 100 µm)" in errors
    assert len(errors) == 2  # forces.no_such_key passes the fake (it knows sections only)
    assert scenecheck.study_errors(str(packsim), studylib.load_study(
        root / "studies" / "quick.yaml", schema, root=root), root) == []


@pytest.mark.skipif(not (ROOT / "build/engine/packsim").exists(),
                    reason="packsim is not built (./run.sh build)")
def test_real_packsim_names_every_bad_key_and_value(tmp_path, root, schema):
    study = studylib.load_study(bad_study(root, tmp_path), schema, root=root)
    study["overrides"]["particles.count"] = "many"
    errors = scenecheck.study_errors(str(root / "build/engine/packsim"), study, root)
    text = "\n".join(errors)
    for key in ("nosuch.section", "forces.no_such_key", "bogus.at_100", "particles.count"):
        assert key in text, text
    assert scenecheck.study_errors(str(root / "build/engine/packsim"), studylib.load_study(
        root / "studies" / "quick.yaml", schema, root=root), root) == []


def test_snakemake_refuses_bad_keys_before_any_job(tmp_path, root):
    packsim, packstat = fake_tools.install(tmp_path / "tools")
    r = subprocess.run([SNAKEMAKE, "-n", "--cores", "1", "--config",
                        f"study={bad_study(root, tmp_path)}", f"packsim={packsim}",
                        f"packstat={packstat}"], cwd=root, capture_output=True, text=True)
    assert r.returncode != 0
    assert "packsim check refuses" in r.stderr + r.stdout
    assert "nosuch.section" in r.stderr + r.stdout and "bogus.at_100" in r.stderr + r.stdout
    assert "simulate_packing" not in r.stdout
