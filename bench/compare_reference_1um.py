#!/usr/bin/python3
"""Issue 5's 1 µm target, measured: the implicit dashpot against the explicit (paper-faithful)
reference on the scene of bench/reference_1um.sh, with the trade-off study's own definitions
(workflow/scripts/tradeofflib.py: differences of seed means, within = |Δ| <= 0.01 in porosity
and 0.1 in mean coordination and <= the reference's seed std; steps speed-up).

    /usr/bin/python3 bench/compare_reference_1um.py [OUTDIR]     (default /work/ref1um)

Reads OUTDIR/variant~{explicit,implicit[-sfF][-farK][-cold]}/d_um~1/seed~*/{packing.h5,analysis/}: only runs that
have finished (a packing and its analysis); prints the table and writes OUTDIR/comparison.md
and comparison.csv (each under a temporary name, then renamed).
"""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))
import tradeofflib as tl  # noqa: E402

outdir = Path(sys.argv[1] if len(sys.argv) > 1 else "/work/ref1um")
if len(sys.argv) > 2 or not outdir.is_dir():
    sys.exit(f"usage: compare_reference_1um.py [OUTDIR]; {outdir}: no such folder")

analyses, packings = [], []
for run in sorted(outdir.glob("variant~*/d_um~1/seed~*")):
    if (run / "packing.h5").is_file() and (run / "analysis" / "summary.csv").is_file():
        analyses.append(str(run / "analysis"))
        packings.append(str(run / "packing.h5"))
if not analyses:
    sys.exit(f"compare_reference_1um.py: no finished run under {outdir}/variant~*/d_um~1/seed~*")

runs = tl.load_runs(analyses, packings)
settings = {
    "reference": "explicit",
    "thresholds": {"porosity": 0.01, "coordination_mean": 0.1},
    "rdf_range_d": [0.8, 3.0],
    "contact_separation": 1.005,
    "sizes": [1],
    "seeds": sorted(int(s) for s in runs["seed"].unique()),
    "overrides": {"particles.count": 369, "box.width_diameters": 6},
    "variants": [
        {"name": "explicit", "set": {"integrator.scheme": "explicit", "time_step.value_s": 2.5e-11},
         "note": "the paper's scheme; 1e-10 s and 5e-11 s are unstable in these beds"},
        {"name": "implicit", "knob": "integrator", "value": "implicit_dashpot",
         "set": {"integrator.scheme": "implicit_dashpot",
                 "integrator.dashpot_solver": "conjugate_gradient",
                 "time_step.safety_factor": 0.2}},
    ],
}
# The implicit setting with options (bench/reference_1um.sh: implicit[-sfF][-farK][-cold]):
# the far-pair update interval, the time-step safety factor, the solve started from zero.
implicit_set = settings["variants"][1]["set"]
for name in sorted(set(runs["variant"]) - {"explicit", "implicit"}):
    if not name.startswith("implicit-"):
        sys.exit(f"compare_reference_1um.py: unknown variant folder variant~{name}")
    changed = {}
    for opt in name.removeprefix("implicit-").split("-"):
        if opt.startswith("far"):
            changed["van_der_waals.far_update_interval_steps"] = int(opt.removeprefix("far"))
        elif opt.startswith("sf"):
            changed["time_step.safety_factor"] = float(opt.removeprefix("sf"))
        elif opt == "cold":
            changed["integrator.dashpot_warm_start"] = False
        else:
            sys.exit(f"compare_reference_1um.py: unknown option {opt!r} in variant folder variant~{name}")
    settings["variants"].append({"name": name, "knob": ", ".join(changed),
                                 "value": ", ".join(str(v) for v in changed.values()),
                                 "set": {**implicit_set, **changed}})
curves = tl.load_curves(analyses, settings["contact_separation"])
table = tl.compare(runs, curves, settings)
text = ("# 1 µm: implicit dashpot against the explicit reference (bench/reference_1um.sh)\n\n"
        + "Runs finished: " + ", ".join(f"{v} seeds {sorted(int(s) for s in p['seed'])}"
                                         for v, p in runs.groupby("variant")) + ".\n\n"
        + tl.to_markdown(table, tl.recommend(table), settings))
print(text)
for name, write in (("comparison.md", lambda p: p.write_text(text)),
                    ("comparison.csv", lambda p: table.to_csv(p, index=False))):
    tmp = outdir / (name + ".tmp")
    write(tmp)
    os.replace(tmp, outdir / name)
