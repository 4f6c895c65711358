"""The wall time to ask a cluster for, per run, from what packsim says of the run's scene.

`packsim check` gives the resolved scene (time step, particle count, end.max_time_s) and the
earliest rest time (the column's fall + one window). Runs have ended at 1.1-2.5 times the
earliest rest time (engine/README.md), never after end.max_time_s, so the steps of a run are
at most min(2.5 x earliest rest, max time) / dt; the wall time is that times N times a cost
per particle-step, with a safety factor. A run that still overruns is stopped by SLURM with
SIGTERM, writes its checkpoint, and its resubmission (restart-times) continues from it.
"""
import math

import yaml

from run_packsim import END_RATIO_RANGE


def run_cost(check_output):
    """(particle-steps, the run's dt) at the upper end of the usual run length."""
    docs = list(yaml.safe_load_all(check_output))
    scene = docs[0]
    limits = docs[1]
    dt = float(scene["time_step"]["value_s"])
    n = int(scene["particles"]["count"])
    simulated = float(scene["end"]["max_time_s"])
    if "earliest_rest_time_s" in limits:  # (a packsim built before it printed it: the cap)
        simulated = min(END_RATIO_RANGE[1] * float(limits["earliest_rest_time_s"]), simulated)
    return simulated / dt * n, dt


def minutes(check_output, ns_per_particle_step, safety, low, high):
    """Whole minutes for SLURM's --time, within [low, high]."""
    particle_steps, _ = run_cost(check_output)
    estimate = safety * particle_steps * ns_per_particle_step * 1e-9 / 60.0
    return int(min(max(math.ceil(estimate), low), high))
