"""Sweeps of any scene key (grid.sweep): validation naming the key, the union of factorials
with a shared point run once, paths, aggregates and Table II keyed by every swept key, each
point through packsim check, and a study that sweeps nothing unchanged (same run folders as
Snakemake's Paramspace over size and seed gave)."""
import copy
import subprocess
from pathlib import Path

import pandas as pd
import pytest
import yaml
from snakemake.utils import Paramspace

import fake_tools
import runpaths
import scenecheck
import studylib

SNAKEMAKE = "/usr/bin/snakemake"
ROOT = Path(__file__).resolve().parents[2]
DENSITY, FRICTION = "material.density_kg_m3", "material.sliding_friction"

SWEEPY = {
    "name": "sweepy", "description": "test only: a density route and a friction route through the scene's values",
    "scene": "scenes/paper.yaml",
    "grid": {"diameters_um": [1000, 100], "seeds": [1, 2], "sweep": [
        {DENSITY: [1250, 2500.0, 5000], FRICTION: [0.3]},
        {"diameters_um": [100], DENSITY: [2500], FRICTION: [0.2, 0.3, 0.4]}]},
    "overrides": {"particles.count": 64},
    "figures": {"wanted": []},
    "reference": {"checks": [{"quantity": "porosity", "tolerance": {
        "abs": 0.05, "source": "test only: the fake tools' porosity follows Table II"}}]},
}


def load(tmp_path, schema, study):
    path = tmp_path / f"{study['name']}.yaml"
    path.write_text(yaml.safe_dump(study, sort_keys=False))
    return studylib.load_study(path, schema, root=ROOT)


def invalid(tmp_path, schema, change):
    study = copy.deepcopy(SWEEPY)
    change(study)
    with pytest.raises(studylib.StudyError) as err:
        load(tmp_path, schema, study)
    return str(err.value)


def test_union_of_factorials_runs_a_shared_point_once(tmp_path, schema):
    study = load(tmp_path, schema, SWEEPY)
    assert studylib.sweep_keys(study) == [DENSITY, FRICTION]
    runs = studylib.runs(study)
    at_1000 = {p for _, p, d, _ in runs if d == "1000"}
    at_100 = [p for _, p, d, s in runs if d == "100" and s == "1"]
    assert len(at_1000) == 3 and len(at_100) == 5  # (2500, 0.3) is in both blocks at 100 µm
    assert len(runs) == 2 * (3 + 5)
    point = ((DENSITY, 2500.0), (FRICTION, 0.3))
    assert runpaths.run_subdir(100, 2, None, point) == \
        "material.density_kg_m3~2500/material.sliding_friction~0.3/d_um~100/seed~2"
    args = studylib.set_arguments(study, "100", "2", None, point)
    assert args[-2:] == ["material.density_kg_m3=2500.0", "material.sliding_friction=0.3"]
    path = f"results/sweepy/runs/{runpaths.run_subdir(100, 2, None, point)}/analysis"
    assert runpaths.parse_sweep(path) == {DENSITY: 2500, FRICTION: 0.3}
    assert runpaths.parse_run(path) == (None, 100.0, 2)


@pytest.mark.parametrize("change, message", [
    (lambda s: s["grid"]["sweep"][1].pop(DENSITY), "grid.sweep.1: lacks material.density_kg_m3"),
    (lambda s: s["grid"]["sweep"][1].update({"material.hamaker_j": [1e-20]}),
     "grid.sweep.1.material.hamaker_j: not swept by the first block"),
    (lambda s: s["grid"]["sweep"][1].update(diameters_um=[50]), "grid.sweep.1.diameters_um.0: 50 is not in grid.diameters_um"),
    (lambda s: s["grid"]["sweep"][0].update({FRICTION: ["a/b"]}), "grid.sweep.0.material.sliding_friction.0: 'a/b' cannot be spelt"),
    (lambda s: s["grid"]["sweep"][0].update({DENSITY: [2500, 2500.0]}), "grid.sweep.0.material.density_kg_m3: [2500, 2500.0] has non-unique elements"),
    (lambda s: s["grid"]["sweep"][0].update({DENSITY: [0.1, 0.10000000000001]}), "grid.sweep.0.material.density_kg_m3.1: 0.10000000000001 is given twice"),
    (lambda s: s["overrides"].update({FRICTION: 0.5}), "overrides.material.sliding_friction: also swept"),
    (lambda s: s["grid"]["sweep"][0].update({"run.seed": [1]}), "grid.sweep.0: must not set"),
    (lambda s: s["grid"]["sweep"][0].update({"nodots": [1]}), "grid.sweep.0: 'nodots': unknown key"),
    (lambda s: s["grid"]["sweep"][0].update({FRICTION: []}), "grid.sweep.0.material.sliding_friction: [] is too short"),
])
def test_bad_sweeps_are_refused_naming_the_key(tmp_path, schema, change, message):
    assert message in invalid(tmp_path, schema, change)


def test_a_block_may_run_fewer_seeds_and_a_shared_point_runs_the_union(tmp_path, schema):
    study = copy.deepcopy(SWEEPY)
    study["grid"]["seeds"] = [1, 2, 3]
    study["grid"]["sweep"][0]["seeds"] = [2]
    study["grid"]["sweep"][1]["seeds"] = [1, 3]
    study = load(tmp_path, schema, study)
    assert studylib.sweep_keys(study) == [DENSITY, FRICTION]  # `seeds` is no scene key
    runs = studylib.runs(study)
    seeds = {}
    for _, point, d, s in runs:
        seeds.setdefault((d, point), []).append(s)
    shared = ((DENSITY, 2500.0), (FRICTION, 0.3))
    assert seeds[("100", shared)] == ["1", "2", "3"]  # in both blocks: the union, in grid order
    assert seeds[("1000", shared)] == ["2"]  # the second block does not run at 1000 µm
    assert seeds[("100", ((DENSITY, 2500), (FRICTION, 0.4)))] == ["1", "3"]
    assert seeds[("1000", ((DENSITY, 5000), (FRICTION, 0.3)))] == ["2"]
    assert len(runs) == 3 + (3 + 1 + 1 + 2 + 2)  # 1000 µm: three points, one seed each


def test_a_block_without_seeds_runs_every_seed_of_its_sizes(tmp_path, schema):
    study = copy.deepcopy(SWEEPY)
    study["grid"]["seeds_by_size"] = [{"d_um": 100, "seeds": [4]}]
    study["grid"]["sweep"][1]["seeds"] = [4]
    study = load(tmp_path, schema, study)
    assert {s for _, _, d, s in studylib.runs(study) if d == "100"} == {"4"}
    assert {s for _, _, d, s in studylib.runs(study) if d == "1000"} == {"1", "2"}


@pytest.mark.parametrize("seeds, message", [
    ([3], "grid.sweep.1.seeds.0: 3 is not a seed of 100 µm"),
    ([1, 1], "grid.sweep.1.seeds: [1, 1] has non-unique elements"),
    ([], "grid.sweep.1.seeds: [] is too short"),
    ([-1], "grid.sweep.1.seeds.0: -1 is less than the minimum of 0"),
])
def test_a_block_seed_must_be_a_seed_of_its_sizes(tmp_path, schema, seeds, message):
    assert message in invalid(tmp_path, schema, lambda s: s["grid"]["sweep"][1].update(seeds=seeds))


def test_a_single_block_may_be_a_mapping(tmp_path, schema):
    study = copy.deepcopy(SWEEPY)
    study["grid"]["sweep"] = {FRICTION: [0.2, 0.3]}
    study = load(tmp_path, schema, study)
    assert studylib.sweep_keys(study) == [FRICTION]
    assert len(studylib.runs(study)) == 2 * 2 * 2


def test_every_point_goes_through_packsim_check(tmp_path, schema):
    study = copy.deepcopy(SWEEPY)
    study["grid"]["sweep"][1]["bogus.key"] = [1]
    study["grid"]["sweep"][0]["bogus.key"] = [2]
    packsim, _ = fake_tools.install(tmp_path / "tools")
    errors = scenecheck.study_errors(str(packsim), load(tmp_path, schema, study), ROOT)
    assert len(errors) == 1 and errors[0].startswith("--set bogus.key: unknown key (at 1000 µm with ")
    assert "100 µm with material.density_kg_m3 = 2500, material.sliding_friction = 0.4, bogus.key = 1" in errors[0]


@pytest.mark.skipif(not (ROOT / "build/engine/packsim").exists(), reason="packsim is not built (./run.sh build)")
def test_real_packsim_refuses_a_swept_value_out_of_range(tmp_path, schema):
    study = copy.deepcopy(SWEEPY)
    study["grid"]["sweep"][1][FRICTION] = [0.3, 20.0]
    errors = scenecheck.study_errors(str(ROOT / "build/engine/packsim"), load(tmp_path, schema, study), ROOT)
    assert len(errors) == 1 and "material.sliding_friction" in errors[0]
    assert "material.sliding_friction = 20" in errors[0]


@pytest.mark.parametrize("name", ["quick", "table2_recommended", "tradeoff_ci", "sensitivity_confirm"])
def test_a_study_that_sweeps_nothing_keeps_its_run_folders(root, schema, name):
    study = studylib.load_study(root / f"studies/{name}.yaml", schema, root=root)
    grid = studylib.run_grid(study)
    columns = ["variant", "d_um", "seed"] if studylib.has_variants(study) else ["d_um", "seed"]
    rows = grid if studylib.has_variants(study) else [r[1:] for r in grid]
    space = Paramspace(pd.DataFrame(rows, columns=columns))
    assert [runpaths.run_subdir(d, s, v, p) for v, p, d, s in studylib.runs(study)] == list(space.instance_patterns)


@pytest.fixture(scope="module")
def sweep_run(tmp_path_factory, request):
    dest = fake_tools.copy_workflow(request.config.rootpath, tmp_path_factory.mktemp("repo"))
    packsim, packstat = fake_tools.install(dest / "fake-tools")
    (dest / "studies/sweepy.yaml").write_text(yaml.safe_dump(SWEEPY, sort_keys=False))
    r = subprocess.run([SNAKEMAKE, "--cores", "2", "--config", f"packsim={packsim}",
                        f"packstat={packstat}", "study=studies/sweepy.yaml"], cwd=dest,
                       capture_output=True, text=True)
    return dest, r


def test_the_workflow_keys_everything_by_the_swept_keys(sweep_run):
    dest, r = sweep_run
    assert r.returncode == 0, r.stdout + r.stderr
    results = dest / "results/sweepy"
    assert len(list(results.glob("runs/*/*/d_um~*/seed~*/packing.h5"))) == 16
    assert (results / "runs/material.density_kg_m3~5000/material.sliding_friction~0.3/d_um~1000/seed~2/analysis/summary.csv").is_file()
    with open(results / "runs/material.density_kg_m3~2500/material.sliding_friction~0.4/d_um~100/seed~1/packing.h5", "rb"):
        pass
    runs = pd.read_csv(results / "aggregate/runs.csv")
    assert list(runs.columns[:4]) == [DENSITY, FRICTION, "d_um", "seed"] and len(runs) == 16
    by = pd.read_csv(results / "aggregate/summary_by_size.csv")
    assert list(by.columns[:4]) == [DENSITY, FRICTION, "d_um", "n_seeds"]
    assert len(by) == 8 and (by["n_seeds"] == 2).all()
    for column in ("porosity_mean", "porosity_std", "coordination_mean_mean", "chi_v_mean_mean",
                   "chi_v_prime_mean_mean", "chi_v_geomean_mean", "chi_v_prime_geomean_mean"):
        assert column in by
    rdf = pd.read_csv(results / "aggregate/rdf_by_size.csv")
    assert list(rdf.columns[:4]) == [DENSITY, FRICTION, "d_um", "r_d"]
    t2 = pd.read_csv(results / "tables/table2.csv")
    assert len(t2) == 8 and list(t2.columns[:3]) == [DENSITY, FRICTION, "d_um"]
    at_scene = (t2[DENSITY] == 2500) & (t2[FRICTION] == 0.3)
    assert t2.loc[at_scene, "porosity_paper"].notna().all() and at_scene.sum() == 2
    assert t2.loc[~at_scene, "porosity_paper"].isna().all()
    md = (results / "tables/table2.md").read_text()
    assert "| material.density_kg_m3 | material.sliding_friction | d (µm) |" in md
    check = pd.read_csv(results / "check/check.csv")
    assert sorted(check["d_um"]) == [100.0, 1000.0] and (check["n_seeds"] == 2).all()
    assert "Reference check PASSED" in r.stdout
    provenance = yaml.safe_load((results / "aggregate/provenance.yaml").read_text())
    assert "material.density_kg_m3~1250/material.sliding_friction~0.3/d_um~1000/seed~1" in provenance
    report = (dest / "paper/generated/sweepy/report.md").read_text()
    assert "material.sliding_friction" in report and "{{" not in report
    with_scene = yaml.safe_load(provenance["material.density_kg_m3~1250/material.sliding_friction~0.3/d_um~1000/seed~1"]["scene_resolved"])
    assert with_scene["material"]["density_kg_m3"] == 1250.0 and with_scene["material"]["sliding_friction"] == 0.3
