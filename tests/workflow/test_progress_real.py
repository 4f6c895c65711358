"""The real packsim's progress lines through run_packsim.py's regexes (HEADER, PROGRESS, FINAL):
a format change in engine/main.cpp that would silence the workflow's progress lines fails
here. A tiny scene (N = 64 at 1000 µm, stopped at 0.03 s of simulated time).

ctest runs it as workflow_progress_real with FINEPACK_PACKSIM set to the built packsim (a
missing binary then fails); under plain pytest it uses build/engine/packsim, or is skipped."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WRAPPER = ROOT / "workflow" / "scripts" / "run_packsim.py"
sys.path.insert(0, str(WRAPPER.parent))
import run_packsim  # noqa: E402

PACKSIM = Path(os.environ.get("FINEPACK_PACKSIM", ROOT / "build" / "engine" / "packsim"))
TINY = ["--set", "particles.count=64", "--set", "box.width_diameters=4.0",
        "--set", "end.max_time_s=0.03", "--set", "run.progress_interval_wall_s=0.01"]

pytestmark = pytest.mark.skipif(not PACKSIM.is_file() and "FINEPACK_PACKSIM" not in os.environ,
                                reason=f"{PACKSIM} is not built (./run.sh build)")


def test_packsims_own_lines_match_the_regexes(tmp_path):
    r = subprocess.run([str(PACKSIM), "run", str(ROOT / "scenes/paper.yaml"), "-o",
                        str(tmp_path / "p.h5"), *TINY], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lines = (r.stderr + r.stdout).splitlines()
    header = [m for m in map(run_packsim.HEADER.search, lines) if m]
    progress = [m for m in map(run_packsim.PROGRESS.search, lines) if m]
    final = [line for line in lines if run_packsim.FINAL.search(line)]
    assert len(header) == 1, lines[:5]
    assert float(header[0]["dt"]) > 0 and float(header[0]["rest"]) > 0
    assert progress, "no progress line matches run_packsim.PROGRESS:\n" + "\n".join(lines[:8])
    last = progress[-1]
    assert 0 < float(last["t"]) <= 0.03 + 1e-9 and float(last["cap"]) == pytest.approx(0.03)
    assert int(last["steps"]) > 0 and float(last["rate"]) > 0
    float(last["disp"]), float(last["speed"])
    assert len(final) == 1 and "max_time after" in final[0]


def test_the_workflows_progress_lines_from_the_real_packsim(tmp_path):
    out = tmp_path / "run" / "packing.h5"
    out.parent.mkdir()
    r = subprocess.run([sys.executable, str(WRAPPER), "--label", "d = 1000 µm, seed 1", "--log",
                        str(out.parent / "simulate.log"), "--interval", "0", "--", str(PACKSIM), "run",
                        str(ROOT / "scenes/paper.yaml"), "-o", str(out), *TINY],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.splitlines()
    steps = [line for line in lines if "steps/s" in line and "time cap in" in line]
    assert steps and all(line.startswith("d = 1000 µm, seed 1: t = ") for line in steps), lines
    assert "of the expected fall" in steps[0]
    assert lines[-1].startswith("d = 1000 µm, seed 1: max_time after ")
