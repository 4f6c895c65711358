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
    ("grid/seeds_by_size", [{"d_um": 7, "seeds": [1]}], "grid.seeds_by_size.0.d_um: 7 is not in grid"),
    ("grid/seeds_by_size", [{"d_um": 100, "seeds": []}], "grid.seeds_by_size.0.seeds"),
    ("grid/seeds_by_size", [{"d_um": 100, "seeds": [2]}, {"d_um": 100, "seeds": [3]}],
     "grid.seeds_by_size.1.d_um: 100 is given twice"),
    ("grid/seeds_by_size", [{"d_um": 1000, "seeds": [2]}],
     "figures.snapshots.seed: 1 is not a seed of the size shown"),
    ("grid/seeds_by_size", [{"d_um": 100, "seeds": [2]}],
     "figures.contact_network.seed: 1 is not a seed of 100 µm"),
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


def test_seeds_by_size(tmp_path, root, schema):
    """Each size its own seeds: fewer at the dear size, more at the cheap one."""
    study = yaml.safe_load((root / "studies" / "quick.yaml").read_text())
    study["grid"]["seeds_by_size"] = [{"d_um": 1000, "seeds": [1, 2, 3]}]
    f = tmp_path / "mine.yaml"
    f.write_text(yaml.safe_dump(study))
    study = studylib.load_study(f, schema, root=root)
    grid = studylib.run_grid(study)
    assert sorted(r[1:] for r in grid) == [("100", "1"), ("1000", "1"), ("1000", "2"), ("1000", "3")]
    assert studylib.seeds_for(study, 100.0) == [1] and studylib.seeds_for(study, 1e3) == [1, 2, 3]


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


# --- variants (the trade-off studies) ------------------------------------------------------

@pytest.mark.parametrize("name", ["tradeoff.yaml", "tradeoff_ci.yaml"])
def test_shipped_tradeoff_studies_are_valid(root, schema, name):
    study = load(root, schema, name)
    ref = study["tradeoff"]["reference"]
    assert studylib.variant(study, ref)["set"].get("integrator.scheme", "explicit") == "explicit"
    assert study["tradeoff"]["thresholds"] == {"porosity": 0.01, "coordination_mean": 0.1}
    schemes = {studylib.scene_settings(study, d, v["name"]).get("integrator.scheme", "explicit")
               for v in study["variants"] for d in studylib.variant_sizes(study, v["name"])}
    assert schemes == {"explicit", "implicit_dashpot"}
    for v in study["variants"]:  # a variant left out somewhere says why
        if len(studylib.variant_sizes(study, v["name"])) < len(study["grid"]["diameters_um"]):
            assert len(v.get("note", "")) > 20, v["name"]


def test_tradeoff_full_study_covers_the_issue(root, schema):
    study = load(root, schema, "tradeoff.yaml")
    assert sorted(study["grid"]["diameters_um"]) == [1, 10, 100, 1000]
    assert len(study["grid"]["seeds"]) >= 3
    knobs = {v.get("knob") for v in study["variants"]}
    for knob in ("integrator.scheme", "van_der_waals.cutoff_force_tolerance",
                 "neighbour.skin_diameters", "particles.count",
                 "van_der_waals.far_update_interval_steps"):
        assert any(k and k.startswith(knob) for k in knobs), knob
    assert any(k and k.startswith("time_step.safety_factor") for k in knobs)
    assert any(k and k.startswith("end.") for k in knobs)
    # explicit 1 µm (~1e9 steps) is not run; the stable mode is
    grid = studylib.run_grid(study)
    at_1um = {v for v, d, _ in grid if d == "1"}
    assert study["tradeoff"]["reference"] not in at_1um and at_1um
    assert all(studylib.scene_settings(study, 1, v).get("integrator.scheme") == "implicit_dashpot"
               for v in at_1um)


def variant_study(root):
    study = yaml.safe_load((root / "studies" / "quick.yaml").read_text())
    study.update({
        "name": "v",
        "overrides": {"time_step.safety_factor": 0.02, "end.max_time_s": 2.0},
        "overrides_by_size": [{"d_um": 100, "set": {"particles.count": 256}}],
        "variants": [
            {"name": "reference", "set": {}},
            {"name": "implicit_sf0.2", "knob": "time_step.safety_factor", "value": 0.2,
             "set": {"integrator.scheme": "implicit_dashpot", "time_step.safety_factor": 0.2}},
            {"name": "n512", "set": {"particles.count": 512}, "diameters_um": [100],
             "note": "only at 100 µm in this test"},
        ],
        "tradeoff": {"reference": "reference"},
    })
    return study


def test_variants_expand_to_their_own_paths(tmp_path, root, schema):
    f = tmp_path / "v.yaml"
    f.write_text(yaml.safe_dump(variant_study(root)))
    study = studylib.load_study(f, schema, root=root)
    grid = studylib.run_grid(study)
    assert ("reference", "1000", "1") in grid and ("implicit_sf0.2", "100", "1") in grid
    assert ("n512", "100", "1") in grid and ("n512", "1000", "1") not in grid
    assert len(grid) == 2 + 2 + 1
    assert studylib.run_subdir(100, 1, "implicit_sf0.2") == "variant~implicit_sf0.2/d_um~100/seed~1"
    assert studylib.run_subdir(100, 1) == "d_um~100/seed~1"
    # defaults filled in
    assert study["tradeoff"]["thresholds"]["porosity"] == 0.01
    assert study["tradeoff"]["rdf_range_d"] == [0.8, 3.0]
    assert studylib.variant(study, "reference")["candidate"] is True
    # order: study overrides < overrides_by_size < the variant's set
    args = studylib.set_arguments(study, "100", "1", "implicit_sf0.2")
    assert "time_step.safety_factor=0.2" in args and "time_step.safety_factor=0.02" not in args
    assert "integrator.scheme=implicit_dashpot" in args and "particles.count=256" in args
    assert "particles.count=512" in studylib.set_arguments(study, "100", "1", "n512")
    assert "time_step.safety_factor=0.02" in studylib.set_arguments(study, "1000", "1", "reference")


def test_a_variant_may_run_fewer_seeds_than_the_grid(tmp_path, root, schema):
    study = variant_study(root)
    study["grid"]["seeds"] = [1, 2, 3]
    study["variants"][1]["seeds"] = [2]
    f = tmp_path / "v.yaml"
    f.write_text(yaml.safe_dump(study))
    grid = studylib.run_grid(studylib.load_study(f, schema, root=root))
    assert [r for r in grid if r[0] == "implicit_sf0.2"] == [("implicit_sf0.2", "1000", "2"),
                                                            ("implicit_sf0.2", "100", "2")]
    assert len([r for r in grid if r[0] == "reference"]) == 2 * 3


def test_without_variants_the_paths_and_arguments_are_unchanged(root, schema):
    study = load(root, schema, "quick.yaml")
    assert not studylib.has_variants(study) and studylib.reference_variant(study) is None
    assert studylib.run_grid(study) == [(None, "1000", "1"), (None, "100", "1")]
    assert studylib.set_arguments(study, "1000", "1") == studylib.set_arguments(study, "1000", "1", None)


BAD_VARIANTS = [  # (change to the variant study, text the message must contain)
    (lambda s: s.pop("tradeoff"), "'tradeoff' is a dependency of 'variants'"),
    (lambda s: s["tradeoff"].update(reference="nope"), "tradeoff.reference: nope is not the name of a variant"),
    (lambda s: s["tradeoff"].update(baseline="nope"), "tradeoff.baseline: nope is not the name of a variant"),
    (lambda s: s["variants"].append({"name": "reference", "set": {}}), "variants.3.name: reference is used twice"),
    (lambda s: s["variants"][2].update(diameters_um=[7]), "variants.2.diameters_um.0: 7 is not in grid"),
    (lambda s: s["variants"][1]["set"].update({"run.seed": 2}), "variants.1.set: must not set"),
    (lambda s: s["variants"][1].update(name="a/b"), "variants.1.name"),
    (lambda s: s["variants"][1].update(colour="red"), "unknown key"),
    (lambda s: s["tradeoff"].update(rdf_range_d=[3, 1]), "tradeoff.rdf_range_d: the lower end"),
    (lambda s: s["variants"][1].update(seeds=[9]), "variants.1.seeds.0: 9 is not in grid.seeds"),
    (lambda s: s["variants"][0].update(diameters_um=[100]), "figures.snapshots.d_um: 1000 is not a size of the reference variant"),
]


@pytest.mark.parametrize("change,expected", BAD_VARIANTS)
def test_bad_variants_name_the_key(tmp_path, root, schema, change, expected):
    study = variant_study(root)
    change(study)
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(study))
    with pytest.raises(studylib.StudyError) as err:
        studylib.load_study(f, schema, root=root)
    assert expected in str(err.value)
