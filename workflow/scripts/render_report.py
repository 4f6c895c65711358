"""Fill paper/report.md.in with generated parts: check, Table II, fits, figures, settings."""
import os
import shutil
import sys
from pathlib import Path

import pandas as pd
import yaml

import checklib
from mdlib import fmt, table

sys.stderr = open(snakemake.log[0], "w")
inp, out = snakemake.input, snakemake.output

CAPTIONS = {  # what each figure shows (words only: the numbers are in the figures)
    "fig02_snapshots": "Fig. 2. Snapshots of the settling bed (side view).",
    "fig03_contact_network": "Fig. 3. Contact network of a central sphere of the packing, by size.",
    "fig04_porosity_vs_size": "Fig. 4. Porosity against particle size, ours and the paper's Table II.",
    "fig05_rdf": "Fig. 5. Radial distribution function g(r).",
    "fig06_angles": "Fig. 6. Angular distribution P(θ) of contact pairs.",
    "fig07_n_within": "Fig. 7. Number of particle centres N(r) within r.",
    "fig08_coordination": "Fig. 8. Coordination number distributions at the contact separation.",
    "fig09_coordination_vs_porosity": "Fig. 9. Mean coordination against porosity, several critical separations, our Eq. 10 fits where made and the paper's.",
    "fig10_vdw_ratio_pdf": "Fig. 10. PDF of log10 χ_v, van der Waals force over weight.",
    "fig11_contact_ratio_pdf": "Fig. 11. PDF of log10 χ_c, contact force over weight.",
    "fig12_porosity_vs_force_ratio": "Fig. 12. Porosity against force ratio, our Eq. 13 fits where made (each sign of β) and the paper's.",
}


def fits_part():
    eq10 = pd.read_csv(inp.eq10)
    rows = [[fmt(r["c"], 4), r["status"], fmt(r.get("N0"), 3, r.get("N0_err")),
             fmt(r.get("m"), 3, r.get("m_err")), fmt(r.get("n"), 3, r.get("n_err")),
             fmt(r.get("rms_residual"), 2), fmt(r["paper_N0"]), fmt(r["paper_m"]), fmt(r["paper_n"])]
            for _, r in eq10.iterrows()]
    text = "Eq. 10, N̄ = N̄₀ (1 + m(1 − ε)⁴)/(1 + n(1 − ε)⁴), fitted over all runs:\n\n"
    text += table(["c", "status", "N̄₀", "m", "n", "rms", "N̄₀ (paper)", "m (paper)", "n (paper)"], rows)
    eq13 = pd.read_csv(inp.eq13)
    rows = [[r["quantity"], r["statistic"], r["beta_sign"], r["status"],
             fmt(r.get("eps0"), 3, r.get("eps0_err")), fmt(r.get("alpha"), 3, r.get("alpha_err")),
             fmt(r.get("beta"), 3, r.get("beta_err")), fmt(r.get("rms_residual"), 2),
             fmt(r["paper_eps0"]), fmt(r["paper_alpha"]), fmt(r["paper_beta"])]
            for _, r in eq13.iterrows()]
    text += "\nEq. 13, ε = ε₀ + (1 − ε₀) exp(α χ^β), fitted over all runs with each sign of β"
    text += " (paper: as printed):\n\n"
    text += table(["χ", "statistic", "β sign", "status", "ε₀", "α", "β", "rms",
                   "ε₀ (paper)", "α (paper)", "β (paper)"], rows)
    text += "\n"
    for q, part in eq13.groupby("quantity", sort=False):
        text += f"- {q}: sign of β the data support: {part['supported_sign'].iloc[0]}.\n"
    return text


def figures_part():
    Path(out.figures).mkdir(parents=True, exist_ok=True)
    here = Path(out.report).parent
    parts = []
    for png in inp.figures:
        name = Path(png).stem
        shutil.copy2(png, Path(out.figures) / Path(png).name)
        rel = os.path.relpath(Path(out.figures) / Path(png).name, here)
        parts.append(f"![{CAPTIONS.get(name, name)}]({rel})\n\n*{CAPTIONS.get(name, name)}*"
                     f" (PDF: `{Path(png).with_suffix('.pdf')}`)\n")
    return "\n".join(parts) if parts else "No figures were requested by this study.\n"


def section_with_figure(title, md, png, caption):
    """A section: its heading, a generated Markdown part, and its figure copied beside the
    report with the caption."""
    Path(out.figures).mkdir(parents=True, exist_ok=True)
    shutil.copy2(png, Path(out.figures) / Path(png).name)
    rel = os.path.relpath(Path(out.figures) / Path(png).name, Path(out.report).parent)
    return (f"## {title}\n\n" + open(md).read() + "\n"
            f"![{caption}]({rel})\n\n*{caption}* (PDF: `{Path(png).with_suffix('.pdf')}`)\n")


def tradeoff_part():
    """The speed/accuracy section, then the sensitivity section where the study has one
    (inputs [md, png] and [md, png]); nothing for a study without variants."""
    if not inp.tradeoff:
        return ""
    md, png = inp.tradeoff[:2]
    text = section_with_figure(
        "Speed against accuracy", md, png,
        "Speed against accuracy: error of each variant against the reference variant, "
        "against its wall time, one column per size, one curve per knob, the default "
        "setting ringed.")
    if len(inp.tradeoff) > 2:
        md, png = inp.tradeoff[2:]
        text += "\n" + section_with_figure(
            "Sensitivity: which choices move porosity and coordination", md, png,
            "Sensitivity: each factor's difference from the baseline, ± 2 standard errors, "
            "one colour per size; dashed: the paper's value minus the baseline's.")
    return text


def flatten(tree, prefix=""):
    if isinstance(tree, dict):
        out_ = {}
        for k, v in tree.items():
            out_.update(flatten(v, f"{prefix}{k}."))
        return out_
    return {prefix[:-1]: tree}


def settings_part():
    runs = pd.read_csv(inp.runs)
    prov = yaml.safe_load(open(inp.provenance))
    cols = ["prov_version", "prov_git_revision", "prov_compiler", "prov_integrator"]
    text = "Code version (from the packing files' provenance):\n\n"
    text += table(["version", "git revision", "compiler", "integrator", "runs"],
                  [[*k, n] for k, n in runs.groupby(cols, dropna=False).size().items()])
    text += "\nRuns:\n\n"
    text += table(["d (µm)", "seed", "stop reason", "simulated time (s)", "time step (s)", "steps",
                   "threads", "wall time (s)", "state hash"],
                  [[fmt(r["d_um"]), r["seed"], r["prov_stop_reason"], fmt(r["prov_simulated_time_s"]),
                    fmt(r["prov_time_step_s"]), fmt(r["prov_steps"], 6), fmt(r["prov_threads"]),
                    fmt(r["prov_wall_time_s"]), f"`{r['prov_state_hash']}`"] for _, r in runs.iterrows()])
    scenes = {run: flatten(yaml.safe_load(p.get("scene_resolved") or "{}") or {})
              for run, p in prov.items()}
    first_run = sorted(scenes)[0]
    keys = sorted(set().union(*scenes.values()))
    varying = [k for k in keys if len({repr(s.get(k)) for s in scenes.values()}) > 1]
    text += "\nScene keys that differ between runs:\n\n"
    text += table(["key", *sorted(scenes)], [[k, *[fmt(scenes[r].get(k)) if not isinstance(
        scenes[r].get(k), list) else str(scenes[r].get(k)) for r in sorted(scenes)]] for k in varying]) \
        if varying else "none\n"
    text += f"\nResolved scene of `{first_run}` (every key, autos filled in by packsim):\n\n```yaml\n"
    text += (prov[first_run].get("scene_resolved") or "(not recorded)").rstrip() + "\n```\n"
    return text


check = pd.read_csv(inp.check_csv)
parts = {
    "study_name": snakemake.params.study_name,
    "study_file": inp.study,
    "description": " ".join(str(snakemake.params.description).split()),
    "statement": checklib.statement(check),
    "check": open(inp.check_md).read(),
    "table2": open(inp.table2).read(),
    "fits": fits_part(),
    "figures": figures_part(),
    "tradeoff": tradeoff_part(),
    "settings": settings_part(),
}
text = open(inp.template).read()
if not parts["tradeoff"]:  # a study without variants: no trade-off section at all
    text = text.replace("{{tradeoff}}\n\n", "")
for key, value in parts.items():
    text = text.replace("{{" + key + "}}", value.strip() if "\n" not in value else value.rstrip())
with open(out.report, "w") as fh:
    fh.write(text)
