"""The build rules with stand-ins for cmake and ninja on PATH: one invocation after a change
rebuilds every tool whose sources changed, before anything it makes is redone, and nothing else.

ninja's stand-in "builds" a target by installing the fake tool (tests/workflow/fake_tools.py)
at build/engine/packsim or build/analysis/packstat and logging the target, so the test sees
which tools were built, in one invocation, and whether every analysis came after its tool."""
import os
import re
import shutil
import stat
import subprocess
import time
from pathlib import Path

import pytest

import fake_tools

SNAKEMAKE = "/usr/bin/snakemake"
TARGET = "results/quick/aggregate/runs.csv"  # the analyses of every run, no figures
FAKE = Path(fake_tools.__file__).resolve()


def _tool(path, body):
    path.write_text("#!/bin/bash\n" + body + "\n")
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def repo(tmp_path, request):
    root = request.config.rootpath
    while not (root / "Snakefile").is_file():
        root = root.parent
    dest = fake_tools.copy_workflow(root, tmp_path / "repo", extra=("engine", "analysis", "cmake"))
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    built = tmp_path / "built"
    _tool(bin_dir / "cmake", "exit 0")
    _tool(bin_dir / "ninja", f"""
target=${{@: -1}}
case "$target" in packsim) out=build/engine/packsim ;; packstat) out=build/analysis/packstat ;; *) exit 1 ;; esac
mkdir -p "$(dirname "$out")"
printf '#!/bin/sh\\nexec /usr/bin/python3 "{FAKE}" %s "$@"\\n' "$target" > "$out"
chmod +x "$out"
echo "$target" >> {built}""")
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}")
    return dest, env, built


def snakemake(repo, *args):
    dest, env, _ = repo
    return subprocess.run([SNAKEMAKE, "--cores", "2", TARGET, *args, "--config", "study=studies/quick.yaml"],
                          cwd=dest, env=env, capture_output=True, text=True)


def built(repo):
    path = repo[2]
    targets = path.read_text().split() if path.exists() else []
    path.unlink(missing_ok=True)
    return sorted(targets)


def edit(path):
    """Touch a source a little later than everything built so far."""
    time.sleep(1.1)
    path.write_text(path.read_text() + "\n// edited\n")


def packstat_sources_outside_analysis(dest):
    """The files analysis/CMakeLists.txt compiles from outside analysis/ (the file seal)."""
    text = (dest / "analysis/CMakeLists.txt").read_text()
    return [dest / p for p in re.findall(r"\$\{CMAKE_SOURCE_DIR\}/(\S+\.cpp)", text)]


def analyses_after_tool(dest):
    tool = (dest / "build/analysis/packstat").stat().st_mtime
    summaries = list(dest.glob("results/quick/runs/*/*/analysis/summary.csv"))
    assert summaries
    return all(s.stat().st_mtime >= tool for s in summaries)


def test_one_invocation_rebuilds_both_tools_after_an_edit_of_each(repo):
    dest = repo[0]
    r = snakemake(repo)
    assert r.returncode == 0, r.stdout + r.stderr
    assert built(repo) == ["packsim", "packstat"]
    edit(next(dest.glob("engine/**/*.cpp")))
    edit(next(dest.glob("analysis/**/*.cpp")))
    r = snakemake(repo)
    assert r.returncode == 0, r.stdout + r.stderr
    assert built(repo) == ["packsim", "packstat"]
    assert analyses_after_tool(dest)
    again = snakemake(repo, "-n")
    assert "Nothing to be done" in again.stdout + again.stderr, again.stdout


def test_an_engine_source_packstat_compiles_rebuilds_packstat(repo):
    dest = repo[0]
    assert snakemake(repo).returncode == 0
    built(repo)
    shared = packstat_sources_outside_analysis(dest)
    assert shared, "analysis/CMakeLists.txt compiles no engine source: update this test"
    for source in shared:
        edit(source)
    r = snakemake(repo)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "packstat" in built(repo)
    assert analyses_after_tool(dest)


def test_an_analysis_edit_rebuilds_packstat_only(repo):
    dest = repo[0]
    assert snakemake(repo).returncode == 0
    built(repo)
    packings = {p: p.stat().st_mtime for p in dest.glob("results/quick/runs/*/*/packing.h5")}
    edit(next(dest.glob("analysis/**/*.cpp")))
    r = snakemake(repo)
    assert r.returncode == 0, r.stdout + r.stderr
    assert built(repo) == ["packstat"]
    assert {p: p.stat().st_mtime for p in packings} == packings  # no simulation redone
    assert analyses_after_tool(dest)
