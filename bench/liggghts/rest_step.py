#!/usr/bin/env python3
"""When the LIGGGHTS run came to rest by packsim's criterion (standard library only).

Usage: rest_step.py OUTDIR --chunk STEPS [--dt 7e-7] [--diameter 1e-3] [--gravity 9.81]
                   [--displacement-tolerance 1e-3] [--speed-tolerance 1e-3]

OUTDIR holds a windows-mode run of in.coarse_1000um (`-var windows 1`): window_0.dump before
the first chunk, window_<k>.dump after chunk k, and log.liggghts. Each chunk must be one of
packsim's rest windows (5 sqrt(d/g) of simulated time, engine/README.md). packsim's rule,
applied at the end of every window: at rest when no particle moved more than
displacement-tolerance x d over the window (unwrapped positions) and the largest speed is below
speed-tolerance x sqrt(g d). Prints one line per window to stderr and, on stdout, key=value
pairs: liggghts_rest_window (the first window at rest, or none), liggghts_rest_steps and
liggghts_rest_loop_s (steps and summed LIGGGHTS loop time of the chunks up to it, the
insertion step included), liggghts_rest_time_s, liggghts_rest_windows_run.
"""
import argparse
import math
import os
import re
import sys


def read_window(path):
    """Unwrapped positions and speeds by id from a dump with id x y z ix iy iz vx vy vz."""
    with open(path) as f:
        lines = f.read().splitlines()
    box = lines.index(next(l for l in lines if l.startswith("ITEM: BOX BOUNDS")))
    lo_hi = [tuple(map(float, lines[box + 1 + a].split()[:2])) for a in range(3)]
    lx, ly = lo_hi[0][1] - lo_hi[0][0], lo_hi[1][1] - lo_hi[1][0]
    head = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    cols = lines[head].split()[2:]
    out = {}
    for l in lines[head + 1:]:
        if not l.strip():
            continue
        r = dict(zip(cols, map(float, l.split())))
        u = (r["x"] + r["ix"] * lx, r["y"] + r["iy"] * ly, r["z"] + r["iz"] * (lo_hi[2][1] - lo_hi[2][0]))
        out[int(r["id"])] = (u, math.sqrt(r["vx"] ** 2 + r["vy"] ** 2 + r["vz"] ** 2))
    return out


def loop_times(log, chunk):
    """LIGGGHTS loop times of the runs of `chunk` steps in order, and of the 1-step insertion."""
    chunks, insertion = [], 0.0
    with open(log) as f:
        for line in f:
            m = re.match(r"Loop time of (\S+) on \d+ procs for (\d+) steps", line)
            if m:
                t, s = float(m.group(1)), int(m.group(2))
                if s == chunk:
                    chunks.append(t)
                elif s == 1 and not chunks:
                    insertion = t
    return chunks, insertion


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("outdir")
    ap.add_argument("--chunk", type=int, required=True, help="steps per window")
    ap.add_argument("--dt", type=float, default=7e-7)
    ap.add_argument("--diameter", type=float, default=1e-3)
    ap.add_argument("--gravity", type=float, default=9.81)
    ap.add_argument("--displacement-tolerance", type=float, default=1e-3)
    ap.add_argument("--speed-tolerance", type=float, default=1e-3)
    a = ap.parse_args()
    chunks, insertion = loop_times(os.path.join(a.outdir, "log.liggghts"), a.chunk)
    if not chunks:
        sys.exit("rest_step.py: no run of %d steps in %s/log.liggghts" % (a.chunk, a.outdir))
    disp_tol = a.displacement_tolerance * a.diameter
    speed_tol = a.speed_tolerance * math.sqrt(a.gravity * a.diameter)
    prev = read_window(os.path.join(a.outdir, "window_0.dump"))
    rest = None
    for k in range(1, len(chunks) + 1):
        path = os.path.join(a.outdir, "window_%d.dump" % k)
        if not os.path.exists(path):
            break
        cur = read_window(path)
        disp = max(math.dist(cur[i][0], prev[i][0]) for i in cur)
        speed = max(v for _, v in cur.values())
        at_rest = disp < disp_tol and speed < speed_tol
        print("window %d (step %d, t = %.4f s): max displacement %.3e d, max speed %.3e sqrt(g d)%s"
              % (k, k * a.chunk, k * a.chunk * a.dt, disp / a.diameter, speed / math.sqrt(a.gravity * a.diameter),
                 "  at rest" if at_rest else ""), file=sys.stderr)
        if at_rest and rest is None:
            rest = k
        prev = cur
    if rest is None:
        print("liggghts_rest_window=none liggghts_rest_windows_run=%d" % len(chunks))
        return
    print("liggghts_rest_window=%d liggghts_rest_steps=%d liggghts_rest_loop_s=%.3f liggghts_rest_time_s=%.4f "
          "liggghts_rest_windows_run=%d"
          % (rest, rest * a.chunk + 1, insertion + sum(chunks[:rest]), rest * a.chunk * a.dt, len(chunks)))


if __name__ == "__main__":
    main()
