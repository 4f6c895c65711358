"""bench/liggghts/rest_step.py: packsim's rest criterion applied to a LIGGGHTS windows run
(synthetic dumps and log, no LIGGGHTS needed)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
REST = ROOT / "bench" / "liggghts" / "rest_step.py"
D = 1e-3           # diameter, m
L = 10 * D         # box side, m
SQRT_GD = (9.81 * D) ** 0.5
CHUNK = 72117


def dump(path, atoms):
    """A LIGGGHTS custom dump: atoms = [(x, y, z, ix, iy, iz, vx, vy, vz)] (ids from 1)."""
    lines = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(len(atoms)),
             "ITEM: BOX BOUNDS pp pp ff", f"0 {L}", f"0 {L}", f"0 {100 * D}",
             "ITEM: ATOMS id x y z ix iy iz vx vy vz"]
    lines += [f"{i + 1} " + " ".join(map(repr, a)) for i, a in enumerate(atoms)]
    path.write_text("\n".join(lines) + "\n")


def write_run(tmp, windows, loop_s=2.0):
    """window_0 .. window_K from a list of per-window states, and a log with their loop times."""
    for k, atoms in enumerate(windows):
        dump(tmp / f"window_{k}.dump", atoms)
    log = ["Loop time of 0.01 on 1 procs for 1 steps with 2 atoms", "Loop time of 1e-07 on 1 procs for 0 steps with 2 atoms"]
    for _ in windows[1:]:
        log += [f"Loop time of {loop_s} on 1 procs for {CHUNK} steps with 2 atoms",
                "Loop time of 1e-07 on 1 procs for 0 steps with 2 atoms"]
    (tmp / "log.liggghts").write_text("\n".join(log) + "\n")


def rest(tmp):
    r = subprocess.run([sys.executable, str(REST), str(tmp), "--chunk", str(CHUNK)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return dict(kv.split("=") for kv in r.stdout.split())


def still(z, v=0.0):
    return (0.5 * L, 0.5 * L, z, 0, 0, 0, v, 0.0, 0.0)


def test_first_window_below_both_tolerances_is_the_rest_window(tmp_path):
    moving = [still(5 * D), still(3 * D, 0.5 * SQRT_GD)]
    slow_but_moved = [still(5 * D), still(3 * D - 2e-3 * D, 0.5e-3 * SQRT_GD)]   # moved 2e-3 d
    fast_but_still = [still(5 * D), still(3 * D - 2e-3 * D, 2e-3 * SQRT_GD)]     # speed 2e-3
    resting = [still(5 * D), still(3 * D - 2.5e-3 * D, 0.2e-3 * SQRT_GD)]        # 5e-4 d, 2e-4
    write_run(tmp_path, [moving, moving, slow_but_moved, fast_but_still, resting, resting])
    out = rest(tmp_path)
    assert out["liggghts_rest_window"] == "4"
    assert int(out["liggghts_rest_steps"]) == 4 * CHUNK + 1
    assert abs(float(out["liggghts_rest_loop_s"]) - (0.01 + 4 * 2.0)) < 1e-9
    assert out["liggghts_rest_windows_run"] == "5"


def test_displacement_is_unwrapped_across_the_periodic_faces(tmp_path):
    # A sphere that crossed the x face between two windows: wrapped x jumps by L, image flag
    # by one; unwrapped it moved 1e-4 d, so the window is at rest.
    before = [(L - 0.5e-4 * D, 0.5 * L, 3 * D, 0, 0, 0, 0.0, 0.0, 0.0)]
    after = [(0.5e-4 * D, 0.5 * L, 3 * D, 1, 0, 0, 0.0, 0.0, 0.0)]
    write_run(tmp_path, [before, after])
    assert rest(tmp_path)["liggghts_rest_window"] == "1"


def test_a_run_that_never_rests_says_so(tmp_path):
    falling = [[still((20 - k) * D, 0.5 * SQRT_GD)] for k in range(4)]
    write_run(tmp_path, falling)
    out = rest(tmp_path)
    assert out["liggghts_rest_window"] == "none"
    assert "liggghts_rest_steps" not in out
