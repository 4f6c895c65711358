"""profiles/slurm on a real single-node SLURM cluster (tests/workflow/slurm_cluster.py, started
here and stopped after), with the real packsim and packstat, on a study of one small run
(N = 128 in a 5 d box at 500 µm, seconds). Skipped where SLURM or the tools are not installed."""
import re
import subprocess
from pathlib import Path

import pytest
import yaml

import fake_tools
import slurm_cluster

ROOT = Path(__file__).resolve().parents[2]
TOOLS = [ROOT / "build/engine/packsim", ROOT / "build/analysis/packstat"]
SKIP = slurm_cluster.missing() or (None if all(t.is_file() for t in TOOLS)
                                   else "packsim and packstat are not built (./run.sh build)")


@pytest.mark.skipif(SKIP is not None, reason=f"no SLURM test: {SKIP}")
def test_one_small_run_on_a_real_slurm_cluster(tmp_path):
    dest = fake_tools.copy_workflow(ROOT, tmp_path / "repo", extra=("profiles",))
    study = {"name": "slurmsmall", "description": "one small run on SLURM",
             "scene": "scenes/paper.yaml", "grid": {"diameters_um": [500], "seeds": [1]},
             "overrides": {"particles.count": 128, "box.width_diameters": 5},
             "figures": {"wanted": ["fig04_porosity_vs_size"]},
             "reference": {"checks": [{"quantity": "porosity", "tolerance": {
                 "abs": 0.03, "source": "test only: the quick study's one-seed estimate"}}]}}
    (dest / "studies/slurmsmall.yaml").write_text(yaml.safe_dump(study))
    with slurm_cluster.Cluster(tmp_path / "cluster") as env:
        env["PATH"] = "/usr/bin:" + env["PATH"]
        r = subprocess.run(["snakemake", "--profile", "profiles/slurm",
                            "--max-status-checks-per-second", "2", "--config",
                            "study=studies/slurmsmall.yaml", f"packsim={TOOLS[0]}",
                            f"packstat={TOOLS[1]}"], cwd=dest, env=env, capture_output=True,
                           text=True, timeout=900)
        jobs = subprocess.run(["scontrol", "show", "job", "-o"], env=env, capture_output=True,
                              text=True).stdout
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "Reference check PASSED" in out and "500 µm: no reference at this size" in out
    states = dict(re.findall(r"JobName=(\S+) .*?JobState=(\S+)", jobs))
    assert states == {"simulate_slurmsmall_d500um_s1": "COMPLETED",
                      "analyse_slurmsmall_d500um_s1": "COMPLETED"}, jobs
    limit = re.search(r"JobName=simulate_\S+ .*?TimeLimit=(\S+)", jobs)[1]
    assert limit != "UNLIMITED"
    assert list((dest / ".snakemake/slurm_logs").glob("rule_simulate_packing*/*.log"))
    assert (dest / "results/slurmsmall/runs/d_um~500/seed~1/analysis").is_dir()
