"""profiles/slurm against stand-ins of the SLURM commands (tests/workflow/fake_slurm.py) and of
the tools: account and partition from SBATCH_ACCOUNT / SBATCH_PARTITION, jobs named by size
and seed, a time limit per run from packsim check, and the other jobs go on after one fails."""
import os
import re
import subprocess

import yaml

import fake_slurm
import fake_tools

SNAKEMAKE = "/usr/bin/snakemake"


def test_slurm_profile(tmp_path, root):
    dest = fake_tools.copy_workflow(root, tmp_path / "repo", extra=("profiles",))
    packsim, packstat = fake_tools.install(tmp_path / "tools")
    bin_dir, state = fake_slurm.install(tmp_path / "slurm")
    study = yaml.safe_load((dest / "studies/quick.yaml").read_text())
    study.update(name="onslurm", grid={"diameters_um": [1000, 100], "seeds": [1]},
                 overrides_by_size=[])
    study["figures"] = {"wanted": ["fig04_porosity_vs_size"]}
    (dest / "studies/onslurm.yaml").write_text(yaml.safe_dump(study))
    env = dict(os.environ, PATH=f"{bin_dir}:/usr/bin:{os.environ['PATH']}",
               SBATCH_ACCOUNT="acme", SBATCH_PARTITION="p1", USER=os.environ.get("USER", "test"),
               FAKE_PACKSIM_FAIL_DIAMETER_M="1e-4")  # the 100 µm run fails
    r = subprocess.run([SNAKEMAKE, "--profile", "profiles/slurm", "--max-status-checks-per-second",
                        "10", "--latency-wait", "5", "--restart-times", "0",
                        "--config", "study=studies/onslurm.yaml", f"packsim={packsim}",
                        "slurm_extra=--qos=long --constraint=avx2",
                        f"packstat={packstat}"], cwd=dest, env=env, capture_output=True,
                       text=True, timeout=600)
    out = r.stdout + r.stderr
    assert r.returncode != 0, out  # one run failed
    sbatch = (state / "sbatch.log").read_text().splitlines()
    names = {re.findall(r"--job-name=(\S+)", line)[-1]: line for line in sbatch}
    assert {"simulate_onslurm_d1000um_s1", "simulate_onslurm_d100um_s1",
            "analyse_onslurm_d1000um_s1"} <= set(names), sbatch
    for line in sbatch:
        assert " -A acme" in line and " -p p1" in line, line
        assert "--qos=long --constraint=avx2" in line, line  # extra flags beside the job name
    minutes = {name: int(re.search(r" -t (\d+)", line)[1]) for name, line in names.items()}
    # The fake's time step is proportional to d: the 100 µm run takes 10x the steps.
    assert minutes["simulate_onslurm_d100um_s1"] > minutes["simulate_onslurm_d1000um_s1"]
    # keep-going: the 1000 µm run was analysed although the 100 µm one failed
    assert (dest / "results/onslurm/runs/d_um~1000/seed~1/analysis").is_dir()
    assert not (dest / "results/onslurm/runs/d_um~100/seed~1/analysis").exists()
    assert list((dest / ".snakemake/slurm_logs/rule_simulate_packing").glob("*.log"))
