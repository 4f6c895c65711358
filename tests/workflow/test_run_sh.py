"""run.sh with stand-ins for dpkg-query, apt-get, sudo, cmake, ninja and snakemake on PATH:
its usage text, what it asks apt for, what it builds, and the last lines of a study run."""
import os
import stat
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _tool(bin_dir, name, body):
    path = bin_dir / name
    path.write_text("#!/bin/bash\n" + body + "\n")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def fake(tmp_path):
    """A bin folder of stand-ins that log their arguments to tmp_path/calls."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    calls = tmp_path / "calls"
    installed = tmp_path / "installed"  # the packages dpkg-query reports installed
    installed.write_text("")
    _tool(bin_dir, "dpkg-query",
          f'grep -qx "${{@: -1}}" {installed} && echo "install ok installed" || exit 1')
    # Every tool run.sh calls is a stand-in (a real ctest here would run the whole suite,
    # this test included, without end).
    for name in ("apt-get", "cmake", "ninja", "ctest"):
        _tool(bin_dir, name, f'echo "{name} $*" >> {calls}')
    _tool(bin_dir, "sudo", '"$@"')
    build = tmp_path / "build"
    build.mkdir()
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}",
               SNAKEMAKE=str(bin_dir / "snakemake"), BUILD_DIR=str(build))
    _tool(bin_dir, "snakemake", f'echo "snakemake $*" >> {calls}')
    return {"bin": bin_dir, "calls": calls, "installed": installed, "env": env}


def run_sh(fake, *args, cwd=ROOT):
    return subprocess.run(["bash", str(cwd / "run.sh"), *args], env=fake["env"], cwd=cwd,
                          capture_output=True, text=True)


def calls(fake):
    return fake["calls"].read_text().splitlines() if fake["calls"].exists() else []


def test_no_arguments_prints_usage_and_exits_2(fake):
    r = run_sh(fake)
    assert r.returncode == 2
    assert "./run.sh quick" in r.stderr and "./run.sh study studies/NAME.yaml" in r.stderr
    assert "set -euo" not in r.stderr + r.stdout and "#" not in r.stderr
    assert calls(fake) == []  # nothing installed or built


def test_apt_waits_for_the_lock_and_keeps_paraview(fake):
    fake["installed"].write_text("python3-paraview\n")
    r = run_sh(fake, "setup")
    assert r.returncode == 0, r.stderr
    apt = [c for c in calls(fake) if c.startswith("apt-get")]
    assert len(apt) == 2 and all("-o DPkg::Lock::Timeout=" in c for c in apt)
    assert "python3-vtk9" not in apt[1] and "cmake" in apt[1]
    assert "waits up to" in r.stderr


def test_vtk_installed_when_paraview_is_absent(fake):
    r = run_sh(fake, "setup")
    assert r.returncode == 0, r.stderr
    assert "python3-vtk9" in [c for c in calls(fake) if " install " in c][0].split()


def _repo_copy(tmp_path):
    """run.sh and one study in a folder of their own (the summary reads results/<name>/)."""
    repo = tmp_path / "repo"
    (repo / "studies").mkdir(parents=True)
    (repo / "run.sh").write_text((ROOT / "run.sh").read_text())
    (repo / "studies/mine.yaml").write_text("name: mine\n")
    return repo


def test_study_builds_the_tools_only_and_ends_with_where_things_are(fake, tmp_path):
    repo = _repo_copy(tmp_path)
    # A workflow whose check fails: the check log says so, snakemake exits 1.
    _tool(fake["bin"], "snakemake",
          "mkdir -p results/mine/logs/check paper/generated/mine\n"
          "echo 'Reference check FAILED (x)' > results/mine/logs/check/check_reference.log\n"
          "touch paper/generated/mine/report.md\n"
          "echo 'snakemake: error' >&2; exit 1")
    r = run_sh(fake, "study", "studies/mine.yaml", cwd=repo)
    assert r.returncode == 1
    ninja = [c for c in calls(fake) if c.startswith("ninja")]
    assert ninja and ninja[-1].split()[-2:] == ["packsim", "packstat"]
    last = r.stdout.strip().splitlines()[-3:]
    assert last[0] == "run.sh: report:  paper/generated/mine/report.md"
    assert last[1].startswith("run.sh: check:   Reference check FAILED")
    assert last[2] == "run.sh: figures: results/mine/figures/"


def test_summary_when_the_workflow_stops_before_the_check(fake, tmp_path):
    repo = _repo_copy(tmp_path)
    _tool(fake["bin"], "snakemake", "exit 1")
    r = run_sh(fake, "study", "studies/mine.yaml", cwd=repo)
    assert r.returncode == 1
    last = r.stdout.strip().splitlines()[-3:]
    assert "(not written)" in last[0] and "not reached" in last[1]


def test_slurm_packages_only_when_asked(fake):
    fake["env"]["FINEPACK_SLURM_TEST"] = "1"
    r = run_sh(fake, "test")
    assert r.returncode == 0, r.stderr
    assert any(c.startswith("ctest") for c in calls(fake))
    install = [c for c in calls(fake) if " install " in c][0].split()
    assert {"munge", "slurmctld", "slurmd", "slurm-client"} <= set(install)
    fake["calls"].unlink()
    del fake["env"]["FINEPACK_SLURM_TEST"]
    run_sh(fake, "test")
    assert "slurmd" not in [c for c in calls(fake) if " install " in c][0].split()


def test_setup_decides_after_another_apt_releases_the_lock(fake, tmp_path):
    """Another apt holds dpkg's lock while it installs python3-paraview: run.sh waits for the
    lock before deciding, so it does not ask for python3-vtk9 (which would remove ParaView)."""
    lock = tmp_path / "lock-frontend"
    lock.write_text("")
    holder = subprocess.Popen(["/usr/bin/python3", "-c", f"""
import fcntl, sys, time
f = open({str(lock)!r}, "w")
fcntl.lockf(f, fcntl.LOCK_EX)
print("locked", flush=True)
time.sleep(2)
open({str(fake['installed'])!r}, "a").write("python3-paraview\\n")
"""], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "locked"
    fake["env"]["FINEPACK_DPKG_LOCK"] = str(lock)
    r = run_sh(fake, "setup")
    holder.wait()
    assert r.returncode == 0, r.stderr
    assert "waiting for the package lock" in r.stderr
    install = [c for c in calls(fake) if " install " in c][0].split()
    assert "python3-vtk9" not in install and "--no-remove" in install


def test_publish_carries_a_study_sections_tables(fake, tmp_path):
    repo = _repo_copy(tmp_path)
    (repo / "paper/generated/mine").mkdir(parents=True)
    (repo / "paper/generated/mine/report.md").write_text("# report\n")
    for part in ("finite_size", "size_distribution", "force_ratio"):
        (repo / f"results/mine/{part}").mkdir(parents=True)
        (repo / f"results/mine/{part}/{part}.csv").write_text("d_um\n1000\n")
    (repo / "results/mine/finite_size/finite_size.md").write_text("- 1000 µm\n")
    r = run_sh(fake, "publish", "mine", cwd=repo)
    assert r.returncode == 0, r.stderr
    published = repo / "paper/published/mine"
    for part in ("finite_size", "size_distribution", "force_ratio"):
        assert (published / f"{part}/{part}.csv").is_file()
    assert (published / "finite_size/finite_size.md").read_text() == "- 1000 µm\n"
