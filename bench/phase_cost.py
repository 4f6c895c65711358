#!/usr/bin/python3
"""Where a packsim run's steps and wall time go, phase by phase, from its progress lines.

    bench/phase_cost.py [--window-sqrt-d-over-g W] RUN.log ...

RUN.log is what `packsim run` prints on stderr (a study keeps it as
results/<study>/logs/runs/.../simulate.log). packsim's first line names the earliest rest time,
"column's fall + one window at t = T s"; the column's fall t_f is T minus the at-rest window
W sqrt(d/g) (W: the scene's end.window_sqrt_d_over_g; 1 in table2_recommended's settings,
5 by default). Each progress line gives the simulated time, the steps so far and the mean
steps per second so far, so the wall time at that line is steps / rate; steps and wall are
interpolated linearly at t_f/2 and t_f. Phases: the column falls (t < t_f/2), the bed forms
(t_f/2 .. t_f), after the fall (the last impacts and the at-rest window). Printed per run:
the share of steps and of wall time in each phase and the mean cost of a step there (us).
A log without the final "settled after" line is skipped with a note.
"""
import argparse
import math
import re
import sys

PROGRESS = re.compile(r"t = ([0-9.e+-]+) s of .*?, (\d+) steps, ([0-9.e+-]+) steps/s")
EARLIEST = re.compile(r"column's fall \+ one window at t = ([0-9.e+-]+) s")
DIAMETER = re.compile(r"\bd = ([0-9.e+-]+) m")
SETTLED = re.compile(r"settled after (\d+) steps, ([0-9.e+-]+) s simulated, ([0-9.]+) s wall")
PHASES = ("the column falls", "the bed forms", "after the fall")


def phases(text: str, window: float, g: float = 9.81):
    """[(steps, wall_s)] for the three phases, or None when the log is not of a finished run."""
    earliest, diameter, settled = EARLIEST.search(text), DIAMETER.search(text), SETTLED.search(text)
    if not (earliest and diameter and settled):
        return None
    t_fall = float(earliest.group(1)) - window * math.sqrt(float(diameter.group(1)) / g)
    points = [(0.0, 0.0, 0.0)]
    for t, steps, rate in PROGRESS.findall(text):
        points.append((float(t), float(steps), float(steps) / float(rate)))
    points.append((float(settled.group(2)), float(settled.group(1)), float(settled.group(3))))

    def at(tq):
        for (t0, s0, w0), (t1, s1, w1) in zip(points, points[1:]):
            if t0 <= tq <= t1:
                f = (tq - t0) / (t1 - t0) if t1 > t0 else 0.0
                return s0 + f * (s1 - s0), w0 + f * (w1 - w0)
        return points[-1][1], points[-1][2]

    total = points[-1][1:]
    half, end = at(0.5 * t_fall), at(t_fall)
    return [half, (end[0] - half[0], end[1] - half[1]), (total[0] - end[0], total[1] - end[1])]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("logs", nargs="+", help="packsim run logs (a study's simulate.log files)")
    ap.add_argument("--window-sqrt-d-over-g", type=float, default=1.0,
                    help="the scene's end.window_sqrt_d_over_g (default 1, table2_recommended's)")
    args = ap.parse_args()
    shown = 0
    for path in args.logs:
        try:
            text = open(path, encoding="utf-8", errors="replace").read()
        except OSError as e:
            print(f"phase_cost.py: cannot read {path}: {e}", file=sys.stderr)
            return 2
        parts = phases(text, args.window_sqrt_d_over_g)
        if parts is None:
            print(f"phase_cost.py: {path}: not a finished packsim run (skipped)", file=sys.stderr)
            continue
        steps = sum(s for s, _ in parts)
        wall = sum(w for _, w in parts)
        cells = [f"{name}: {100 * s / steps:.0f} % of steps, {100 * w / wall:.0f} % of wall, "
                 f"{1e6 * w / s if s else float('nan'):.0f} us a step" for name, (s, w) in zip(PHASES, parts)]
        print(f"{path}: {steps:.0f} steps, {wall:.1f} s | " + " | ".join(cells))
        shown += 1
    return 0 if shown else 1


if __name__ == "__main__":
    sys.exit(main())
