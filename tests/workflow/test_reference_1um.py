"""bench/collect_reference_1um.py and compare_reference_1um.py --runs-csv: the record of the
1 µm reference runs, and the target's rule applied to it."""
import csv
import subprocess
import sys
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parents[2]
COLLECT = ROOT / "bench" / "collect_reference_1um.py"
COMPARE = ROOT / "bench" / "compare_reference_1um.py"


def run(*args):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True)


def fake_run(outdir, variant, seed, porosity, coordination, steps, state_hash, d_um=1):
    """A finished run folder as bench/reference_1um.sh leaves it (only what the tools read)."""
    d = outdir / f"variant~{variant}" / f"d_um~{d_um}" / f"seed~{seed}"
    (d / "analysis").mkdir(parents=True)
    (d / "analysis" / "summary.csv").write_text(
        "n_particles,porosity,coordination_mean,coordination_mean_c1.005\n"
        f"369,{porosity},{coordination + 0.5},{coordination}\n")
    (d / "analysis" / "rdf.csv").write_text("r_d,g\n1.0,2.0\n")
    with h5py.File(d / "packing.h5", "w") as h5:
        g = h5.create_group("provenance")
        for key, value in {"steps": steps, "simulated_time_s": 6.4e-3, "time_step_s": 2.2e-9,
                           "wall_time_s": 100.0, "stop_reason": "settled", "state_hash": state_hash,
                           "git_revision": "abc", "dashpot_mean_sweeps": 5.5}.items():
            g.attrs[key] = value
    return d


def table_rows(text):
    """The printed table's rows, keyed by their first column (the variant)."""
    return {line.split("|")[1].strip(): line for line in text.splitlines() if line.startswith("| ")}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_collect_records_new_runs_keeps_old_rows_and_copies_the_run(tmp_path):
    out, results = tmp_path / "runs", tmp_path / "results"
    results.mkdir()
    (results / "runs.csv").write_text(
        "variant,seed,porosity,coordination_mean_c1_005,steps,simulated_time_s,time_step_s,"
        "wall_time_s,stop_reason,state_hash,git_revision\n"
        "explicit,1,0.86,2.21,255420344,0.0064,2.5e-11,16100,settled,ffa8,1130a3a\n"
        "implicit,1,0.80,2.00,1,0.0064,2.2e-9,1,settled,old,old\n")
    fake_run(out, "implicit", 1, 0.8559, 2.2848, 2903084, "b07a")
    r = run(COLLECT, out, results)
    assert r.returncode == 0, r.stderr
    got = {(x["variant"], x["seed"]): x for x in rows(results / "runs.csv")}
    assert set(got) == {("explicit", "1"), ("implicit", "1")}
    assert got[("explicit", "1")]["state_hash"] == "ffa8"          # an old row whose folder is gone
    assert got[("implicit", "1")]["state_hash"] == "b07a"          # replaced by the new run
    assert float(got[("implicit", "1")]["porosity"]) == 0.8559
    assert float(got[("implicit", "1")]["dashpot_mean_sweeps"]) == 5.5
    kept = results / "runs" / "variant~implicit" / "d_um~1" / "seed~1"
    assert (kept / "packing.h5").is_file() and (kept / "analysis" / "rdf.csv").is_file()
    assert not list(results.rglob("*.tmp"))
    # Collecting again changes nothing.
    before = (results / "runs.csv").read_text()
    assert run(COLLECT, out, results).returncode == 0
    assert (results / "runs.csv").read_text() == before


def test_collect_refuses_an_analysis_without_the_contact_separation(tmp_path):
    d = fake_run(tmp_path / "runs", "implicit", 1, 0.85, 2.3, 10, "h")
    (d / "analysis" / "summary.csv").write_text("n_particles,porosity,coordination_mean\n369,0.85,2.3\n")
    r = run(COLLECT, tmp_path / "runs", tmp_path / "results")
    assert r.returncode != 0 and "coordination_mean_c1.005" in r.stderr
    assert not (tmp_path / "results" / "runs.csv").exists()


def test_collect_files_another_size_under_its_own_name_and_refuses_mixed_sizes(tmp_path):
    out = tmp_path / "runs"
    fake_run(out, "explicit-win1", 1, 0.78, 2.6, 2.2e8, "e2", d_um=2)
    results = tmp_path / "bench" / "results"
    r = run(COLLECT, out, results / "reference_2um")
    assert r.returncode == 0, r.stderr
    assert (results / "reference_2um" / "runs" / "variant~explicit-win1" / "d_um~2" / "seed~1" / "packing.h5").is_file()
    fake_run(out, "implicit", 1, 0.78, 2.6, 1e6, "i1", d_um=1)
    r = run(COLLECT, out, tmp_path / "mixed")
    assert r.returncode != 0 and "several sizes" in r.stderr
    assert not (tmp_path / "mixed").exists()


def test_the_rule_on_recorded_rows(tmp_path):
    # Explicit: ε 0.856 ± 0.004, N̄ 2.22 ± 0.02 (three seeds). "close" differs by −0.002 / +0.01:
    # within. "connected" by +0.15 in N̄: outside 0.1. "spread" by +0.03 in N̄: inside 0.1 but
    # outside the explicit seeds' std (0.02).
    header = "variant,seed,porosity,coordination_mean_c1_005,steps,stop_reason\n"
    lines = []
    for s, (e, n) in enumerate([(0.852, 2.20), (0.856, 2.22), (0.860, 2.24)], start=1):
        lines.append(f"explicit,{s},{e},{n},255000000,settled")
        lines.append(f"close,{s},{e - 0.002},{n + 0.01},2550000,settled")
        lines.append(f"connected,{s},{e},{n + 0.15},2550000,settled")
        lines.append(f"spread,{s},{e},{n + 0.03},25500000,settled")
    csv_path = tmp_path / "runs.csv"
    csv_path.write_text(header + "\n".join(lines) + "\n")
    r = run(COMPARE, "--runs-csv", csv_path)
    assert r.returncode == 0, r.stderr
    table = table_rows(r.stdout)
    assert table["explicit"].rstrip().endswith("| reference |")
    assert "| yes |" in table["close"] and "| 100.0 |" in table["close"]
    assert "no (N̄)" in table["connected"]
    assert "no (N̄)" in table["spread"] and "| 10.0 |" in table["spread"]
    assert (tmp_path / "comparison_runs.md").read_text() == r.stdout.rstrip("\n") + "\n"


def test_the_rule_takes_the_one_explicit_variant_as_reference(tmp_path):
    # A reference with the at-rest window option (explicit-win1) is the reference; two explicit
    # variants are refused, since which one is the reference would be a guess.
    header = "variant,seed,porosity,coordination_mean_c1_005,steps,stop_reason\n"
    rows_ = [f"explicit-win1,{s},0.78,{2.5 + 0.01 * s},200000000,settled" for s in (1, 2, 3)]
    rows_ += [f"implicit-sf0.4-pwd-win1,{s},0.78,{2.5 + 0.01 * s + 0.2},2000000,settled" for s in (1, 2, 3)]
    csv_path = tmp_path / "reference_2um" / "runs.csv"
    csv_path.parent.mkdir()
    csv_path.write_text(header + "\n".join(rows_) + "\n")
    r = run(COMPARE, "--runs-csv", csv_path)
    assert r.returncode == 0, r.stderr
    table = table_rows(r.stdout)
    assert table["explicit-win1"].rstrip().endswith("| reference |")
    assert "no (N̄)" in table["implicit-sf0.4-pwd-win1"] and "| +0.200 |" in table["implicit-sf0.4-pwd-win1"]
    csv_path.write_text(header + "\n".join(rows_ + ["explicit,1,0.78,2.5,300000000,settled"]) + "\n")
    r = run(COMPARE, "--runs-csv", csv_path)
    assert r.returncode != 0 and "exactly one explicit variant" in r.stderr
