"""The SLURM time per run (workflow/scripts/runtimelib.py) from packsim check's two documents."""
import yaml

import runtimelib
from run_packsim import END_RATIO_RANGE


def check_output(dt, n, max_time, rest):
    scene = {"time_step": {"value_s": dt}, "particles": {"count": n}, "end": {"max_time_s": max_time}}
    return yaml.safe_dump(scene) + "---\n" + yaml.safe_dump({"earliest_rest_time_s": rest})


def test_minutes_follow_the_steps_to_the_usual_end():
    text = check_output(dt=1e-6, n=1000, max_time=5.0, rest=0.4)
    steps = END_RATIO_RANGE[1] * 0.4 / 1e-6
    assert runtimelib.run_cost(text) == (steps * 1000, 1e-6)
    expected = 2 * steps * 1000 * 500e-9 / 60  # safety 2, 500 ns a particle-step
    assert runtimelib.minutes(text, 500, 2, 1, 10**6) == -(-expected // 1)


def test_the_time_cap_and_the_bounds():
    capped = check_output(dt=1e-6, n=1000, max_time=0.1, rest=0.4)  # ends at max_time first
    assert runtimelib.run_cost(capped)[0] == 0.1 / 1e-6 * 1000
    text = check_output(dt=1e-6, n=1000, max_time=5.0, rest=0.4)
    assert runtimelib.minutes(text, 500, 2, 60, 10**6) == 60  # at least the floor
    assert runtimelib.minutes(text, 500, 2, 1, 5) == 5  # at most the ceiling
