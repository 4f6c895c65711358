#!/usr/bin/python3
"""Two variants of one study compared seed by seed: porosity, mean coordination, steps.

    bench/paired_difference.py results/STUDY VARIANT_A VARIANT_B

For every size and seed that both variants ran, B minus A in porosity ε and mean coordination
N̄ (packstat's summary.csv, the study's analysis settings) and B's steps as a share of A's
(the packing's provenance). The trade-off table compares each variant with the reference's
seed means; this compares two runs of the same seed, which is the right comparison when B
differs from A only in when it stops (end.window_sqrt_d_over_g): B's trajectory is A's, cut
earlier, so every difference is what the bed did between the two stops, free of seed scatter.
"""
import pathlib
import sys

import h5py
import pandas as pd

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "workflow" / "scripts"))
from runpaths import parse_run  # noqa: E402


def runs(study, variant):
    out = {}
    for summary in sorted((study / "runs" / f"variant~{variant}").glob("d_um~*/seed~*/analysis/summary.csv")):
        _, d_um, seed = parse_run(summary.relative_to(study / "runs"))
        s = pd.read_csv(summary).iloc[0]
        with h5py.File(summary.parents[1] / "packing.h5", "r") as f:
            prov = f["provenance"].attrs
            steps = int(prov["steps"])
        out[(d_um, seed)] = (float(s["porosity"]), float(s["coordination_mean"]), steps)
    return out


def main() -> int:
    if len(sys.argv) != 4:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    study = pathlib.Path(sys.argv[1])
    a, b = runs(study, sys.argv[2]), runs(study, sys.argv[3])
    both = sorted(set(a) & set(b))
    if not both:
        print(f"paired_difference.py: {study}: no size and seed that both {sys.argv[2]} and "
              f"{sys.argv[3]} ran (with analysis/summary.csv)", file=sys.stderr)
        return 2
    print(f"{sys.argv[3]} − {sys.argv[2]} in {study}")
    print("| d (µm) | seed | Δε | ΔN̄ | steps B / A | steps A | steps B |")
    print("|---|---|---|---|---|---|---|")
    for key in both:
        ea, na, sa = a[key]
        eb, nb, sb = b[key]
        print(f"| {key[0]:g} | {key[1]} | {eb - ea:+.2g} | {nb - na:+.3g} | {sb / sa:.3f} | {sa} | {sb} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
