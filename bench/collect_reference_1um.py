#!/usr/bin/python3
"""Records the finished runs of bench/reference_1um.sh in the repository, so that a comparison
can be made again once the run folders (outside git, and lost with the machine) are gone.

    /usr/bin/python3 bench/collect_reference_1um.py OUTDIR [RESULTS]
        OUTDIR   the runs' folder (bench/reference_1um.sh's OUTDIR), one size D per folder
        RESULTS  default bench/results/reference_<D>um

For every finished run OUTDIR/variant~V/d_um~D/seed~S (a packing and its analysis):
  - one row of RESULTS/runs.csv (porosity and N̄ at c = 1.005 from packstat's summary.csv;
    steps, simulated time, time step, wall time, stop reason, state hash, git revision and the
    dashpot passes per application from the packing's /provenance; wall time includes any
    time the run was paused), replacing a row of the same variant and seed and keeping the
    others (rows of runs whose folders are gone stay as they were recorded);
  - the run itself, packing.h5 and packstat's analysis/ (≈ 0.2 MB), under
    RESULTS/runs/variant~V/d_um~D/seed~S/: the run folders' layout, so that
    `bench/compare_reference_1um.py RESULTS/runs` compares them again, g(r) included.
Every file is written under a temporary name, then renamed.
"""
import csv
import os
import shutil
import sys
from pathlib import Path

import h5py

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow" / "scripts"))
from runpaths import format_size, parse_run  # noqa: E402  (the one reader of run paths)

COLUMNS = ["variant", "seed", "porosity", "coordination_mean_c1_005", "steps", "simulated_time_s",
           "time_step_s", "wall_time_s", "stop_reason", "state_hash", "git_revision", "dashpot_mean_sweeps"]


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def row_of(run):
    with open(run / "analysis" / "summary.csv", newline="") as f:
        summary = next(csv.DictReader(f))
    if "coordination_mean_c1.005" not in summary:
        sys.exit(f"collect_reference_1um.py: {run}/analysis/summary.csv has no coordination_mean_c1.005 "
                 "(packstat must run with --contact-separation 1.005)")
    with h5py.File(run / "packing.h5", "r") as h5:
        prov = {k: text(v) for k, v in h5["provenance"].attrs.items()}
    variant, _, seed = parse_run(run)
    return {"variant": variant, "seed": str(seed),
            "porosity": summary["porosity"], "coordination_mean_c1_005": summary["coordination_mean_c1.005"],
            **{k: prov.get(k, "") for k in COLUMNS[4:]}}


def main():
    if not 2 <= len(sys.argv) <= 3:
        sys.exit(__doc__)
    outdir = Path(sys.argv[1])
    if not outdir.is_dir():
        sys.exit(f"collect_reference_1um.py: {outdir}: no such folder")
    runs = [r for r in sorted(outdir.glob("variant~*/d_um~*/seed~*"))
            if (r / "packing.h5").is_file() and (r / "analysis" / "summary.csv").is_file()]
    sizes = sorted({format_size(parse_run(r)[1]) for r in runs}, key=float)
    if len(sizes) > 1:
        sys.exit(f"collect_reference_1um.py: {outdir} holds runs of several sizes ({', '.join(sizes)} µm): "
                 "one size per OUTDIR")
    d_um = sizes[0] if sizes else "1"
    results = Path(sys.argv[2] if len(sys.argv) > 2 else
                   Path(__file__).resolve().parent / "results" / f"reference_{d_um}um")
    table = results / "runs.csv"
    rows = {}
    if table.is_file():
        with open(table, newline="") as f:
            for r in csv.DictReader(f):
                rows[(r["variant"], r["seed"])] = r
    for run in runs:
        r = row_of(run)
        rows[(r["variant"], r["seed"])] = r
        keep = results / "runs" / run.relative_to(outdir)
        (keep / "analysis").mkdir(parents=True, exist_ok=True)
        for src in [run / "packing.h5", *sorted((run / "analysis").glob("*.csv"))]:
            dst = keep / src.relative_to(run)
            shutil.copyfile(src, dst.with_name(dst.name + ".tmp"))
            os.replace(dst.with_name(dst.name + ".tmp"), dst)
        print(f"{r['variant']} seed {r['seed']}: porosity {float(r['porosity']):.4f}, "
              f"N {float(r['coordination_mean_c1_005']):.3f}, {r['steps']} steps, {r['stop_reason']}, "
              f"{r['state_hash']} ({r['git_revision']})")
    results.mkdir(parents=True, exist_ok=True)
    tmp = table.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for key in sorted(rows, key=lambda k: (k[0], int(k[1]))):
            w.writerow(rows[key])
    os.replace(tmp, table)
    print(f"collect_reference_1um.py: {len(runs)} finished run(s) recorded; {table}: {len(rows)} rows")


if __name__ == "__main__":
    main()
