"""Aggregation over synthetic runs written by fake_tools (layouts of docs/interfaces.md)."""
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
