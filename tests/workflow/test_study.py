"""Study files: the shipped ones are valid; a bad one names the offending key."""
import copy
import subprocess

import pytest
import yaml

import studylib


def load(root, schema, name):
    return studylib.load_study(root / "studies" / name, schema, root=root)


@pytest.mark.parametrize("name", ["quick.yaml", "table2.yaml"])
def test_shipped_studies_are_valid(root, schema, name):
    study = load(root, schema, name)
    assert study["analysis"]["contact_separation"] in study["analysis"]["critical_separations"]
    assert study["figures"]["wanted"], "defaults fill the figure list"
    for check in study["reference"]["checks"]:
        assert len(check["tolerance"]["source"]) > 10


def test_table2_covers_the_paper(root, schema):
    study = load(root, schema, "table2.yaml")
    assert sorted(study["grid"]["diameters_um"]) == [1, 2, 5, 10, 20, 50, 100, 200, 1000]
    assert len(study["grid"]["seeds"]) >= 3
    assert len(study["analysis"]["critical_separations"]) > 1


def test_quick_has_a_coarse_and_a_fine_size(root, schema):
    sizes = load(root, schema, "quick.yaml")["grid"]["diameters_um"]
    assert max(sizes) >= 1000 and min(sizes) <= 100


def mutate(study, path, value):
    study = copy.deepcopy(study)
    keys = path.split("/")
    node = study
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node[k]
    last = keys[-1]
    if value is KeyError:
        del node[last]
    elif isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return study


BAD = [  # (path to change, new value, text the message must contain)
    ("name", KeyError, "'name' is a required property"),
    ("name", "has space", "name:"),
    ("grid/seeds", [-1], "grid.seeds.0"),
    ("grid/diameters_um", [], "grid.diameters_um"),
    ("overrides", {"run.seed": 3}, "overrides: must not set"),
    ("overrides", {"notdotted": 3}, "overrides"),
    ("analysis", {"sample": "cube"}, "analysis.sample"),
    ("reference/checks/0/tolerance", {"abs": 0.03}, "reference.checks.0.tolerance: 'source'"),
    ("reference/checks/0/tolerance/abs", -1, "reference.checks.0.tolerance.abs"),
    ("reference/checks/0/quantity", "density", "reference.checks.0.quantity"),
    ("typo_key", 1, "unknown key"),
    ("figures/snapshots", {"d_um": 3}, "figures.snapshots.d_um: 3 is not in grid"),
    ("reference/checks/0/d_um", [7], "reference.checks.0.d_um.0: 7 is not in grid"),
    ("scene", "scenes/missing.yaml", "scene: file scenes/missing.yaml not found"),
]


@pytest.mark.parametrize("path,value,expected", BAD)
def test_bad_study_names_the_key(tmp_path, root, schema, path, value, expected):
    good = yaml.safe_load((root / "studies" / "quick.yaml").read_text())
    bad = mutate(good, path, value) if path != "typo_key" else {**good, "typo_key": 1}
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(bad))
    with pytest.raises(studylib.StudyError) as err:
        studylib.load_study(f, schema, root=root)
    assert expected in str(err.value)


def test_coarse_limits_only_for_porosity(tmp_path, root, schema):
    study = yaml.safe_load((root / "studies" / "quick.yaml").read_text())
    study["reference"]["checks"][1]["against"] = "coarse_limits"
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(study))
    with pytest.raises(studylib.StudyError, match="coarse_limits applies to porosity only"):
        studylib.load_study(f, schema, root=root)


def test_set_arguments(root, schema):
    study = load(root, schema, "quick.yaml")
    study["overrides"] = {"forces.dashpot_tension": "clip", "end.max_time_s": 2.0,
                          "forces.gravity": True}
    study["overrides_by_size"] = [{"d_um": 100, "set": {"end.max_time_s": 1.5,
                                                        "output.snapshot_times_s": [0.0, 0.1]}}]
    args = studylib.set_arguments(study, "100", "2")
    assert args[0] == "particles.diameter_m=1.000000e-04"
    assert args[1] == "run.seed=2"
    assert "forces.dashpot_tension=clip" in args
    assert "forces.gravity=true" in args
    assert "end.max_time_s=1.5" in args and "end.max_time_s=2.0" not in args
    assert "output.snapshot_times_s=[0.0, 0.1]" in args
    assert "end.max_time_s=2.0" in studylib.set_arguments(study, "1000", "1")
    # every value parses back (as packsim parses it: YAML)
    for a in args:
        yaml.safe_load(a.split("=", 1)[1])


def test_analysis_arguments(root, schema):
    args = studylib.analysis_arguments(load(root, schema, "quick.yaml"))
    assert args[args.index("--critical-separations") + 1] == "1.005,1.02,1.05"
    assert args[args.index("--sample") + 1] == "slab"


def test_snakemake_rejects_bad_study_before_any_job(tmp_path, root):
    f = tmp_path / "bad.yaml"
    f.write_text("name: x\ndescription: y\nscene: scenes/paper.yaml\n"
                 "grid: {diameters_um: [1000], seeds: [one]}\nreference: {checks: []}\n")
    r = subprocess.run(["/usr/bin/snakemake", "-n", "--config", f"study={f}"], cwd=root,
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "grid.seeds.0: 'one' is not of type 'integer'" in r.stdout + r.stderr
    assert "Job stats" not in r.stdout + r.stderr
