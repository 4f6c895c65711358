"""bench/phase_cost.py: a run's steps and wall time split at half the column's fall and at the
fall, from packsim's progress lines (a synthetic log with known answers)."""
import math
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "bench"))
import phase_cost  # noqa: E402

D = 1e-5                      # m
WINDOW = math.sqrt(D / 9.81)  # one at-rest window, s
T_FALL = 0.010                # s


def log(lines):
    head = (f"packsim: N = 64, d = {D:g} m, dt = 1e-07 s (vdw_well), threads = 1, "
            f"column's fall + one window at t = {T_FALL + WINDOW:.9g} s\n")
    body = "".join(f"packsim: t = {t:.9g} s of 5, {s} steps, {s / w:.9g} steps/s, KE = 1 J\n" for t, s, w in lines)
    t, s, w = lines[-1]
    return head + body + f"packsim: settled after {s} steps, {t:.9g} s simulated, {w:.3f} s wall, 1 x\n"


def test_phases_split_steps_and_wall_at_half_the_fall_and_the_fall():
    # 1000 steps and 1 s to t_f/2, 1000 steps and 4 s more to t_f, 500 steps and 2 s after.
    text = log([(0.005, 1000, 1.0), (0.010, 2000, 5.0), (0.012, 2500, 7.0)])
    (s1, w1), (s2, w2), (s3, w3) = phase_cost.phases(text, window=1.0)
    assert (round(s1), round(s2), round(s3)) == (1000, 1000, 500)
    assert (round(w1, 6), round(w2, 6), round(w3, 6)) == (1.0, 4.0, 2.0)


def test_interpolates_between_progress_lines():
    # One line past the fall: t_f/2 = 0.005 lies halfway to t = 0.010 (steps and wall linear).
    text = log([(0.010, 2000, 4.0), (0.020, 3000, 6.0)])
    (s1, w1), (s2, w2), _ = phase_cost.phases(text, window=1.0)
    assert round(s1) == 1000 and round(w1, 6) == 2.0
    assert round(s2) == 1000 and round(w2, 6) == 2.0


def test_the_window_moves_the_fall():
    # With a window of 5 sqrt(d/g) the same first line ends 4 windows earlier.
    text = log([(0.005, 1000, 1.0), (0.010, 2000, 5.0), (0.012, 2500, 7.0)])
    assert phase_cost.phases(text, window=5.0) != phase_cost.phases(text, window=1.0)


def test_an_unfinished_run_is_skipped_and_no_run_fails(tmp_path):
    unfinished = tmp_path / "unfinished.log"
    unfinished.write_text(log([(0.005, 1000, 1.0)]).rsplit("packsim: settled", 1)[0])
    r = subprocess.run([sys.executable, str(ROOT / "bench/phase_cost.py"), str(unfinished)],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "not a finished packsim run" in r.stderr
    finished = tmp_path / "finished.log"
    finished.write_text(log([(0.005, 1000, 1.0), (0.010, 2000, 5.0), (0.012, 2500, 7.0)]))
    r = subprocess.run([sys.executable, str(ROOT / "bench/phase_cost.py"), str(finished)],
                       capture_output=True, text=True)
    assert r.returncode == 0
    assert "the column falls: 40 % of steps, 14 % of wall, 1000 us a step" in r.stdout
