#!/usr/bin/python3
"""How much of a run's particle-time is spent by particles that no longer move: the bound on
what putting resting particles to sleep (no integration, no pair forces) could save.

    bench/quiet_fraction.py PACKING.h5 [--tolerance-d 1e-4 ...]

PACKING.h5 is a packsim output with many snapshots (output.snapshot_times_s at a fine,
regular spacing). For each interval between consecutive snapshots and each particle, the
particle counts as quiet when it moved less than tolerance x d over the interval (positions
are wrapped into the periodic box, so a displacement is taken to the nearest image). The
quiet fraction is the time-weighted share of (particle, interval) pairs that are quiet; the
run's particle-steps scale with simulated time at a fixed step, so it bounds the share of
the run a sleeping scheme could skip (a real one also needs the particle's neighbours quiet
and pays to wake). Printed per tolerance, with the share before and after the last
particle's expected landing (the column's fall).
"""
import argparse
import sys

import h5py
import numpy as np
import yaml


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("packing", help="packsim output with snapshots")
    ap.add_argument("--tolerance-d", type=float, nargs="+", default=[1e-3, 1e-4, 1e-5],
                    help="quiet: displacement over an interval below this many diameters")
    args = ap.parse_args()
    try:
        f = h5py.File(args.packing, "r")
    except OSError as e:
        print(f"quiet_fraction.py: cannot read {args.packing}: {e}", file=sys.stderr)
        return 2
    with f:
        snaps = sorted(f["snapshots"].keys()) if "snapshots" in f else []
        if len(snaps) < 3:
            print(f"quiet_fraction.py: {args.packing} has {len(snaps)} snapshots; "
                  "set output.snapshot_times_s to many, evenly spaced times", file=sys.stderr)
            return 2
        t = np.array([f["snapshots"][s].attrs["time"] for s in snaps])
        x = np.stack([f["snapshots"][s]["position"][()] for s in snaps])
        d = 2.0 * float(f["particles/radius"][0])
        box = float(f["box"].attrs["length_x"])  # square periodic box (docs/interfaces.md §2)
        g = float(yaml.safe_load(f["scene"].attrs["resolved"])["forces"]["gravity_m_s2"])
    dx = np.diff(x, axis=0)
    dx[..., :2] -= box * np.round(dx[..., :2] / box)
    disp = np.linalg.norm(dx, axis=2)  # (intervals, particles), m
    dt = np.diff(t)
    height = x[0, :, 2].max()
    t_fall = np.sqrt(2.0 * height / g)
    before = t[1:] <= t_fall
    w = np.broadcast_to(dt[:, None], disp.shape)  # each (interval, particle) weighted by its time
    print(f"{args.packing}: N = {x.shape[1]}, d = {d:.3g} m, {len(dt)} intervals of "
          f"{dt.mean():.3g} s to t = {t[-1]:.4g} s; column's fall {t_fall:.4g} s")
    print("tolerance (d per interval) | quiet share of particle-time | before the fall ends | after")
    for tol in args.tolerance_d:
        quiet = disp < tol * d
        share = (w * quiet).sum() / w.sum()
        b = (w[before] * quiet[before]).sum() / max(w[before].sum(), 1e-300)
        a = (w[~before] * quiet[~before]).sum() / max(w[~before].sum(), 1e-300)
        print(f"{tol:g} | {share:.3f} | {b:.3f} | {a:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
