"""workflow/scripts/run_packsim.py with a stand-in packsim that prints packsim's header and
progress lines: progress on stderr, signals passed on, a finished run reused once Snakemake
has deleted its outputs, and not reused when anything that makes the run differs."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py

ROOT = Path(__file__).resolve().parents[2]
WRAPPER = ROOT / "workflow" / "scripts" / "run_packsim.py"

# Prints the lines run_packsim.py reads (formats of engine/main.cpp), then writes OUT.h5 (with
# the provenance packsim writes) and OUT.vtp; on SIGTERM/SIGINT exits 4 as packsim does.
STAND_IN = r'''#!/usr/bin/python3
import signal, sys, time
import h5py
args = sys.argv[1:]
out = args[args.index("-o") + 1]
with open(out + ".calls", "a") as fh:
    fh.write("run\n")
signal.signal(signal.SIGTERM, lambda s, f: sys.exit(4))
signal.signal(signal.SIGINT, lambda s, f: sys.exit(4))
steps = int(args[args.index("--steps") + 1]) if "--steps" in args else 3
print("packsim: N = 8, d = 0.0005 m, dt = 0.001 s (vdw_well), threads = 1, "
      "column's fall + one window at t = 1 s", file=sys.stderr, flush=True)
for k in range(1, steps + 1):
    t = 0.2 * k
    print(f"packsim: t = {t:.4g} s of 5, {200 * k} steps, 1000 steps/s, 8000 particle-steps/s, "
          "KE = 1e-07 J, at-rest: displacement 3 x tol, speed 2 x tol, left: <= 1:00:00 (time cap)",
          file=sys.stderr, flush=True)
    time.sleep(0.3)
with h5py.File(out + ".tmp", "w") as f:
    f["/particles/position"] = [[0.0, 0.0, 0.0]]
    f.create_group("provenance").attrs["state_hash"] = "abc"
import os
os.replace(out + ".tmp", out)
open(out[:-3] + ".vtp", "w").write("<VTKFile/>")
print("packsim: settled after 600 steps, 0.6 s simulated, 1 s wall", flush=True)
'''


def stand_in(tmp_path):
    tool = tmp_path / "packsim"
    tool.write_text(STAND_IN)
    tool.chmod(0o755)
    scene = tmp_path / "scene.yaml"
    scene.write_text("particles: {count: 8}\n")
    return tool, scene, tmp_path / "run" / "packing.h5"


def wrapper(tool, scene, out, *extra, interval="0"):
    out.parent.mkdir(exist_ok=True)
    return [sys.executable, str(WRAPPER), "--label", "d = 500 µm, seed 1",
            "--log", str(out.parent / "simulate.log"), "--interval", interval, "--",
            str(tool), "run", str(scene), "-o", str(out), *extra]


def runs(out):
    return Path(str(out) + ".calls").read_text().count("run")


def test_progress_lines_and_the_final_line(tmp_path):
    tool, scene, out = stand_in(tmp_path)
    r = subprocess.run(wrapper(tool, scene, out), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.splitlines()
    assert lines[0].startswith("d = 500 µm, seed 1: t = ") and "% of the expected fall" in lines[0]
    assert "1,000 steps/s" in lines[0] and "time cap in" in lines[0]
    assert lines[-1] == "d = 500 µm, seed 1: settled after 600 steps, 0.6 s simulated, 1 s wall"
    assert "packsim: t = 0.6 s" in (out.parent / "simulate.log").read_text()


def test_progress_line_numbers():
    sys.path.insert(0, str(WRAPPER.parent))
    import run_packsim
    p = {"t": "0.2", "cap": "5", "rate": "1000", "disp": "3", "speed": "2"}
    # dt 1e-3 s at 1000 steps/s: 1 simulated s per wall s; the fall and a window end at 1 s,
    # runs end at 1.1-2.5 x that: 0.9-2.3 s left; the cap (5 s) 4.8 s away.
    assert run_packsim.progress_line("x", 1e-3, 1.0, p) == (
        "x: t = 0.2 s (20 % of the expected fall), 1,000 steps/s, left ≈ 0:00:01–0:00:02; "
        "time cap in 0:00:05")
    late = run_packsim.progress_line("x", 1e-3, 1.0, {**p, "t": "3"})
    assert "past the expected fall: 3.00 × its time" in late and "settling (displacement 3" in late


def test_finished_run_is_reused_after_its_outputs_were_deleted(tmp_path):
    tool, scene, out = stand_in(tmp_path)
    assert subprocess.run(wrapper(tool, scene, out)).returncode == 0
    os.remove(out)  # what Snakemake does to outputs it thinks incomplete, before the rerun
    os.remove(out.with_suffix(".vtp"))
    r = subprocess.run(wrapper(tool, scene, out), capture_output=True, text=True)
    assert r.returncode == 0 and "reusing the complete packing" in r.stderr
    assert runs(out) == 1
    with h5py.File(out) as f:
        assert f["/provenance"].attrs["state_hash"] == "abc"
    assert out.stat().st_mtime >= scene.stat().st_mtime


def test_not_reused_when_the_run_differs(tmp_path):
    tool, scene, out = stand_in(tmp_path)
    assert subprocess.run(wrapper(tool, scene, out)).returncode == 0
    assert subprocess.run(wrapper(tool, scene, out, "--steps", "1")).returncode == 0  # arguments
    assert runs(out) == 2
    scene.write_text("particles: {count: 9}\n")  # the scene file
    assert subprocess.run(wrapper(tool, scene, out, "--steps", "1")).returncode == 0
    assert runs(out) == 3
    Path(str(out) + ".done").write_bytes(b"not HDF5")  # a damaged kept copy
    assert subprocess.run(wrapper(tool, scene, out, "--steps", "1")).returncode == 0
    assert runs(out) == 4


def test_sigterm_is_passed_on_and_packsims_status_returned(tmp_path):
    tool, scene, out = stand_in(tmp_path)
    p = subprocess.Popen(wrapper(tool, scene, out, "--steps", "100"), stderr=subprocess.PIPE)
    log = out.parent / "simulate.log"
    deadline = time.monotonic() + 30
    while "steps/s" not in (log.read_text() if log.exists() else "") and time.monotonic() < deadline:
        time.sleep(0.1)
    p.send_signal(signal.SIGTERM)  # to the wrapper only, not to its process group
    assert p.wait(timeout=30) == 4
    assert not out.exists() and not Path(str(out) + ".done").exists()
