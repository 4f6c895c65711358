"""Aggregation over synthetic runs written by fake_tools (layouts of docs/interfaces.md)."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import aggregatelib as agg
import fake_tools


@pytest.fixture
def runs(tmp_path):
    packings, analyses = [], []
    for d_um in (1000, 100):
        for seed in (1, 2):
            run = tmp_path / "runs" / f"d_um~{d_um:g}" / f"seed~{seed}"
            run.mkdir(parents=True)
            scene = {"particles": {"diameter_m": d_um * 1e-6, "count": 64}, "run": {"seed": seed}}
            fake_tools.write_packing(run / "packing.h5", scene)
            fake_tools.write_analysis(run / "analysis", run / "packing.h5", [1.005, 1.02], 1.005)
            packings.append(str(run / "packing.h5"))
            analyses.append(str(run / "analysis"))
    return packings, analyses


def test_run_of_reads_the_path():
    assert agg.run_of("results/q/runs/d_um~2.5/seed~3/analysis") == (2.5, 3)
    with pytest.raises(ValueError):
        agg.run_of("results/q/runs/other/analysis")


def test_run_table_and_by_size(runs):
    packings, analyses = runs
    table = agg.run_table(analyses, packings)
    assert list(table["d_um"]) == [100, 100, 1000, 1000]
    assert list(table["seed"]) == [1, 2, 1, 2]
    assert (table["prov_stop_reason"] == "settled").all()
    assert "coordination_mean_c1.02" in table
    bs = agg.by_size(table)
    assert list(bs["n_seeds"]) == [2, 2]
    sub = table[table["d_um"] == 100]["porosity"]
    assert bs.loc[bs["d_um"] == 100, "porosity_mean"].iloc[0] == pytest.approx(sub.mean())
    assert bs.loc[bs["d_um"] == 100, "porosity_std"].iloc[0] == pytest.approx(sub.std(ddof=1))


def test_single_seed_has_no_std(runs):
    packings, analyses = runs
    bs = agg.by_size(agg.run_table(analyses[:1], packings[:1]))
    assert bs["n_seeds"].iloc[0] == 1 and np.isnan(bs["porosity_std"].iloc[0])


def test_curves_by_size(runs):
    _, analyses = runs
    rdf = agg.curves_by_size(analyses, "rdf.csv", ["r_d"], ["g", "n_within"])
    assert set(rdf["d_um"]) == {100, 1000} and (rdf["n_seeds"] == 2).all()
    one = pd.read_csv(f"{analyses[0]}/rdf.csv")
    assert len(rdf[rdf["d_um"] == 1000]) == len(one)


def test_histogram_bins_missing_in_one_seed_count_as_zero(tmp_path):
    dirs = []
    for seed, rows in ((1, [(0.5, 2.0), (1.5, 1.0)]), (2, [(0.5, 1.0)])):
        d = tmp_path / "d_um~10" / f"seed~{seed}" / "analysis"
        d.mkdir(parents=True)
        pd.DataFrame(rows, columns=["theta_deg", "pdf"]).to_csv(d / "angles.csv", index=False)
        dirs.append(str(d))
    out = agg.curves_by_size(dirs, "angles.csv", ["theta_deg"], ["pdf"], fill_value=0.0)
    assert out.set_index("theta_deg")["pdf_mean"].to_dict() == {0.5: 1.5, 1.5: 0.5}


def write_runs(tmp_path, sigmas, sizes=(1000, 5), seeds=(1, 2)):
    """Fake runs of a lognormal width sweep (None: a monosized study without a sweep)."""
    packings, analyses = [], []
    for sigma in sigmas:
        for d_um in sizes:
            for seed in seeds:
                sweep = f"particles.lognormal.geometric_std~{sigma:g}/" if sigma is not None else ""
                run = tmp_path / "runs" / f"{sweep}d_um~{d_um:g}" / f"seed~{seed}"
                run.mkdir(parents=True)
                scene = {"particles": {"diameter_m": d_um * 1e-6, "count": 200}, "run": {"seed": seed}}
                if sigma is not None:
                    scene["particles"].update(size_distribution="lognormal",
                                              lognormal={"geometric_std": sigma, "truncation_std": 2.0})
                fake_tools.write_packing(run / "packing.h5", scene)
                fake_tools.write_analysis(run / "analysis", run / "packing.h5", [1.005], 1.005)
                packings.append(str(run / "packing.h5"))
                analyses.append(str(run / "analysis"))
    return packings, analyses


def test_monosized_runs_get_no_class_columns_byte_for_byte(tmp_path):
    packings, analyses = write_runs(tmp_path, [None])
    assert all((Path(a) / "size_classes.csv").is_file() for a in analyses)  # one class each
    runs = agg.run_table(analyses, packings)
    before = (runs.to_csv(index=False), agg.by_size(runs).to_csv(index=False))
    with_classes = agg.with_size_classes(runs, analyses)
    assert (with_classes.to_csv(index=False), agg.by_size(with_classes).to_csv(index=False)) == before


def test_polydisperse_runs_carry_each_class_coordination(tmp_path):
    packings, analyses = write_runs(tmp_path, [1.0, 1.5])
    runs = agg.with_size_classes(agg.run_table(analyses, packings), analyses)
    key = "particles.lognormal.geometric_std"
    wide, mono = runs[runs[key] == 1.5], runs[runs[key] == 1.0]
    for k in range(5):
        assert wide[f"coordination_mean_class_{k}"].notna().all()
        assert mono[f"coordination_mean_class_{k}"].isna().all()  # one class: no per-class N̄
    assert "coordination_mean_class_5" not in runs
    first = wide.iloc[0]
    adir = next(a for a in analyses if f"{key}~1.5/d_um~{first['d_um']:g}/seed~{first['seed']}" in a)
    classes = pd.read_csv(Path(adir) / "size_classes.csv")
    assert first["coordination_mean_class_4"] == pytest.approx(classes["coordination_mean"].iloc[4])
    assert first["diameter_mean_d_class_0"] < first["diameter_mean_d_class_4"]
    by = agg.by_size(runs, [key])
    row = by[(by[key] == 1.5) & (by["d_um"] == first["d_um"])].iloc[0]
    assert row["coordination_mean_class_4_mean"] == pytest.approx(
        wide[wide["d_um"] == first["d_um"]]["coordination_mean_class_4"].mean())
    dist = agg.curves_by_size(analyses, "size_distribution.csv", ["population"], ["d50_d", "geometric_std"])
    assert set(dist["population"]) == {"scene", "packing", "sample"}
