#!/usr/bin/python3
"""The stable scheme's error at 1 µm, measured: the implicit dashpot against the explicit (paper-faithful)
reference on the scene of bench/reference_1um.sh, with the trade-off study's own definitions
(workflow/scripts/tradeofflib.py: differences of seed means, within = |Δ| <= 0.01 in porosity
and 0.1 in mean coordination and <= the reference's seed std; steps speed-up).

    /usr/bin/python3 bench/compare_reference_1um.py OUTDIR     (bench/reference_1um.sh's OUTDIR)

Reads OUTDIR/variant~{explicit[-winW][-spdS],implicit[-sfF][-farK][-cold][-pwd][-winW][-spdS]}/d_um~D/seed~*/
{packing.h5,analysis/} (one size D per OUTDIR; the one explicit folder is the reference): only
runs that have finished (a packing and its analysis); prints the table and writes
OUTDIR/comparison.md and comparison.csv (each under a temporary name, then renamed).

    /usr/bin/python3 bench/compare_reference_1um.py --runs-csv [RUNS.csv]
        (default bench/results/reference_1um/runs.csv)

The same rule on the recorded rows (bench/collect_reference_1um.py) instead of the run
folders: porosity, N̄ and steps only (no g(r) distance); prints the table and writes
comparison_runs.md beside RUNS.csv.
"""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))
import tradeofflib as tl  # noqa: E402
from runpaths import parse_run  # noqa: E402  (the one reader of run paths)



def the_reference(variants, where):
    """The one explicit variant (explicit[-options]) among `variants`: the reference; exits if
    there is none or more than one, since which one is the reference would be a guess."""
    references = sorted(v for v in set(variants) if v.split("-")[0] == "explicit")
    if len(references) != 1:
        sys.exit(f"compare_reference_1um.py: {where} needs exactly one explicit variant, has {references or 'none'}")
    return references[0]


def from_runs_csv(path):
    """The target's quantities from recorded rows: per variant seed means and stds (ddof 1) of
    ε and N̄, differences from explicit, tradeofflib's within rule, steps speed-up."""
    import pandas as pd
    runs = pd.read_csv(path)
    reference = the_reference(runs["variant"], path)
    g = runs.groupby("variant")
    s = pd.DataFrame({"n_seeds": g.size(), "seeds": g["seed"].apply(lambda x: " ".join(str(v) for v in sorted(x))),
                      "eps": g["porosity"].mean(), "eps_std": g["porosity"].std(ddof=1),
                      "N": g["coordination_mean_c1_005"].mean(), "N_std": g["coordination_mean_c1_005"].std(ddof=1),
                      "steps": g["steps"].mean(), "settled": g["stop_reason"].apply(lambda x: bool((x == "settled").all()))})
    ref = s.loc[reference]
    lines = [f"# {path.parent.name}: every recorded mode against the explicit reference `{reference}` ({path.name})", "",
             "Rule (workflow/scripts/tradeofflib.py): |Δε| ≤ 0.01 and |ΔN̄| ≤ 0.1, each also ≤ the explicit "
             "seeds' std; porosity and N̄ at c = 1.005; std over seeds (ddof 1). g(r) distances need the "
             "run folders (the other mode of this script).", "",
             "| variant | seeds | ε | N̄ | Δε | ΔN̄ | steps | steps speed-up | within |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, r in s.sort_values("steps").iterrows():
        de, dn = r["eps"] - ref["eps"], r["N"] - ref["N"]
        ok_e = tl._within(de, 0.01, ref["eps_std"], ref["n_seeds"])
        ok_n = tl._within(dn, 0.1, ref["N_std"], ref["n_seeds"])
        verdict = ("reference" if name == reference else
                   ("yes" if ok_e and ok_n and r["settled"] else
                    "no (" + ", ".join(w for w, ok in (("ε", ok_e), ("N̄", ok_n), ("settled", r["settled"])) if not ok) + ")"))
        sd = lambda v, f: f"{v:{f}}" if r["n_seeds"] >= 2 else "–"  # no std from one seed
        lines.append(f"| {name} | {r['seeds']} | {r['eps']:.4f} ± {sd(r['eps_std'], '.4f')} | {r['N']:.3f} ± {sd(r['N_std'], '.3f')} | "
                     f"{de:+.4f} | {dn:+.3f} | {r['steps']:,.0f} | {ref['steps'] / r['steps']:.1f} | {verdict} |")
    text = "\n".join(lines) + "\n"
    print(text)
    out = path.parent / "comparison_runs.md"
    tmp = out.with_suffix(".md.tmp")
    tmp.write_text(text)
    os.replace(tmp, out)


if len(sys.argv) > 1 and sys.argv[1] == "--runs-csv":
    if len(sys.argv) > 3:
        sys.exit("usage: compare_reference_1um.py --runs-csv [RUNS.csv]")
    csv_path = Path(sys.argv[2] if len(sys.argv) > 2 else Path(__file__).resolve().parent / "results" / "reference_1um" / "runs.csv")
    if not csv_path.is_file():
        sys.exit(f"compare_reference_1um.py: {csv_path}: no such file")
    from_runs_csv(csv_path)
    sys.exit(0)

if len(sys.argv) != 2:
    sys.exit("usage: compare_reference_1um.py OUTDIR | --runs-csv [RUNS.csv]")
outdir = Path(sys.argv[1])
if not outdir.is_dir():
    sys.exit(f"usage: compare_reference_1um.py OUTDIR; {outdir}: no such folder")

analyses, packings, sizes = [], [], set()
for run in sorted(outdir.glob("variant~*/d_um~*/seed~*")):
    if (run / "packing.h5").is_file() and (run / "analysis" / "summary.csv").is_file():
        analyses.append(str(run / "analysis"))
        packings.append(str(run / "packing.h5"))
        sizes.add(int(parse_run(run)[1]))
if not analyses:
    sys.exit(f"compare_reference_1um.py: no finished run under {outdir}/variant~*/d_um~*/seed~*")
if len(sizes) != 1:
    sys.exit(f"compare_reference_1um.py: {outdir} holds runs of several sizes {sorted(sizes)} µm: "
             "one size per OUTDIR (bench/reference_1um.sh D_UM=...)")
d_um = sizes.pop()

runs = tl.load_runs(analyses, packings)
reference = the_reference(runs["variant"], outdir)


def scene_counts(packing):
    """particles.count and box.width_diameters of a packing's resolved scene."""
    import h5py
    import yaml
    with h5py.File(packing, "r") as h5:
        resolved = h5["scene"].attrs["resolved"]
    scene = yaml.safe_load(resolved.decode() if isinstance(resolved, bytes) else resolved)
    return {"particles.count": scene["particles"]["count"], "box.width_diameters": scene["box"]["width_diameters"]}


scenes = {tuple(scene_counts(p).items()) for p in packings}
if len(scenes) != 1:
    sys.exit(f"compare_reference_1um.py: the runs under {outdir} differ in N or box width: {sorted(scenes)}")
explicit_set = {"integrator.scheme": "explicit", **({"time_step.value_s": 2.5e-11} if d_um == 1 else {})}
settings = {
    "reference": reference,
    "thresholds": {"porosity": 0.01, "coordination_mean": 0.1},
    "rdf_range_d": [0.8, 3.0],
    "contact_separation": 1.005,
    "sizes": [d_um],
    "seeds": sorted(int(s) for s in runs["seed"].unique()),
    "overrides": dict(scenes.pop()),
    "variants": [],
}


def options(name):
    """The keys a variant folder's options set (bench/reference_1um.sh: MODE's options)."""
    changed = {}
    for opt in name.split("-")[1:]:
        if opt.startswith("far"):
            changed["van_der_waals.far_update_interval_steps"] = int(opt.removeprefix("far"))
        elif opt.startswith("sf"):
            changed["time_step.safety_factor"] = float(opt.removeprefix("sf"))
        elif opt == "cold":
            changed["integrator.dashpot_warm_start"] = False
        elif opt == "pwd":
            changed["integrator.contact_velocity"] = "predicted_with_dashpot"
        elif opt.startswith("spd"):
            changed["end.speed_tolerance"] = float(opt.removeprefix("spd"))
        elif opt.startswith("win"):
            w = float(opt.removeprefix("win"))
            changed["end.window_sqrt_d_over_g"] = w
            changed["end.displacement_tolerance_diameters"] = 2e-4 * w
        else:
            sys.exit(f"compare_reference_1um.py: unknown option {opt!r} in variant folder variant~{name}")
    return changed


implicit_set = {"integrator.scheme": "implicit_dashpot", "integrator.dashpot_solver": "conjugate_gradient",
                "time_step.safety_factor": 0.2}
for name in [reference] + sorted(set(runs["variant"]) - {reference}):
    kind = name.split("-")[0]
    if kind not in ("explicit", "implicit"):
        sys.exit(f"compare_reference_1um.py: unknown variant folder variant~{name}")
    changed = options(name)
    variant = {"name": name, "knob": ", ".join(changed) or "integrator",
               "value": ", ".join(str(v) for v in changed.values()) or kind,
               "set": {**(explicit_set if kind == "explicit" else implicit_set), **changed}}
    if name == reference and d_um == 1:
        variant["note"] = "the paper's scheme; 1e-10 s and 5e-11 s are unstable in these beds"
    settings["variants"].append(variant)
curves = tl.load_curves(analyses, settings["contact_separation"])
table = tl.compare(runs, curves, settings)
text = (f"# {d_um} µm: implicit dashpot against the explicit reference (bench/reference_1um.sh)\n\n"
        + "Runs finished: " + ", ".join(f"{v} seeds {sorted(int(s) for s in p['seed'])}"
                                         for v, p in runs.groupby("variant")) + ".\n\n"
        + tl.to_markdown(table, tl.recommend(table), settings))
print(text)
for name, write in (("comparison.md", lambda p: p.write_text(text)),
                    ("comparison.csv", lambda p: table.to_csv(p, index=False))):
    tmp = outdir / (name + ".tmp")
    write(tmp)
    os.replace(tmp, outdir / name)
