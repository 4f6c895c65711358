"""Fill paper/report.md.in with generated parts: check, Table II, fits, figures, settings.

The figures' captions are workflow/report/<figure>.rst, the same text the HTML report of
`snakemake --report` shows."""
import os
import shutil
import sys
from pathlib import Path

import pandas as pd
import yaml

import checklib
import runpaths
from mdlib import fmt, table

def fits_part(inp):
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


def caption_text(path):
    """A caption file's text as one line (reST paragraphs read as plain Markdown)."""
    return " ".join(Path(path).read_text().split())


def figures_part(inp, out):
    Path(out.figures).mkdir(parents=True, exist_ok=True)
    here = Path(out.report).parent
    captions = {Path(c).stem: caption_text(c) for c in inp.captions}
    in_sections = {str(getattr(inp, name, None)) for name, _, _ in STUDY_SECTIONS}
    parts = []
    for png in inp.figures:
        if str(png) in in_sections:  # shown with its section
            continue
        name = Path(png).stem
        caption = captions.get(name, name)
        shutil.copy2(png, Path(out.figures) / Path(png).name)
        rel = os.path.relpath(Path(out.figures) / Path(png).name, here)
        parts.append(f"![{caption}]({rel})\n\n*{caption}* (PDF: `{Path(png).with_suffix('.pdf')}`)\n")
    if parts:
        return "\n".join(parts)
    if inp.figures:
        return "Every figure of this study is shown with its section above.\n"
    return "No figures were requested by this study.\n"


def section_with_figure(out, title, md, png, caption):
    """A section: its heading, a generated Markdown part, and its figure copied beside the
    report with the caption."""
    Path(out.figures).mkdir(parents=True, exist_ok=True)
    shutil.copy2(png, Path(out.figures) / Path(png).name)
    rel = os.path.relpath(Path(out.figures) / Path(png).name, Path(out.report).parent)
    return (f"## {title}\n\n" + open(md).read() + "\n"
            f"![{caption}]({rel})\n\n*{caption}* (PDF: `{Path(png).with_suffix('.pdf')}`)\n")


# The studies of swept keys' sections (common.smk's STUDY_SECTIONS): input names of the
# Markdown part and of the figure, and the heading; the caption is the figure's own.
STUDY_SECTIONS = (
    ("force_ratio_png", "force_ratio_md",
     "Force ratio: do the routes of size, Hamaker constant and density collapse?"),
    ("size_distribution_png", "size_distribution_md",
     "Size distribution: what polydispersity does to a cohesive and a coarse packing"),
    ("finite_size_png", "finite_size_md",
     "Finite size: is Table II converged in the number of particles, and at what cost?"),
)


def optional_part(inp, out):
    """The optional sections in the template's {{tradeoff}} slot: speed against accuracy and
    sensitivity for a study with variants, the sections of the studies of swept keys for one
    whose figures.wanted names their figures; nothing otherwise (common.smk's report_sections)."""
    text = tradeoff_part(inp, out)
    captions = {Path(c).stem: caption_text(c) for c in inp.captions}
    for png, md, title in STUDY_SECTIONS:
        if getattr(inp, md, None) is None:
            continue
        png = getattr(inp, png)
        text += ("\n" if text else "") + section_with_figure(
            out, title, getattr(inp, md), png, captions.get(Path(png).stem, Path(png).stem))
    return text


def tradeoff_part(inp, out):
    """The speed/accuracy section, then the sensitivity section where the study has one;
    nothing for a study without variants (common.smk's report_sections)."""
    if getattr(inp, "tradeoff_md", None) is None:
        return ""
    text = section_with_figure(
        out, "Speed against accuracy", inp.tradeoff_md, inp.tradeoff_png,
        "Speed against accuracy: error of each variant against the reference variant, "
        "against its wall time, one column per size, one curve per knob, the default "
        "setting ringed.")
    if getattr(inp, "sensitivity_md", None) is not None:
        text += "\n" + section_with_figure(
            out, "Sensitivity: which choices move porosity and coordination", inp.sensitivity_md,
            inp.sensitivity_png,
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


def _cell(value):
    return str(value) if isinstance(value, list) else fmt(value)


def _values(values):
    """One cell for the runs of a size: their value, or each seed's where they differ (a run of
    consecutive integers as a range: seeds 1-5)."""
    distinct = list(dict.fromkeys(_cell(v) for v in values))
    if len(distinct) == 1:
        return distinct[0]
    ints = [v for v in values if isinstance(v, int) and not isinstance(v, bool)]
    if len(ints) == len(values) > 2 and sorted(ints) == list(range(min(ints), max(ints) + 1)):
        return f"{min(ints)}–{max(ints)}"
    return ", ".join(distinct)


def varying_keys_table(scenes):
    """The scene keys that differ between runs: one row a key, one column a size in numeric
    order (not one column a run)."""
    keys = sorted(set().union(*scenes.values()))
    varying = [k for k in keys if len({repr(s.get(k)) for s in scenes.values()}) > 1]
    if not varying:
        return "none\n"
    by_size = {}
    for run in sorted(scenes, key=runpaths.run_of):
        by_size.setdefault(runpaths.run_of(run)[0], []).append(scenes[run])
    sizes = sorted(by_size)
    return table(["key", *[f"{fmt(d)} µm" for d in sizes]],
                 [[f"`{k}`", *[_values([s.get(k) for s in by_size[d]]) for d in sizes]]
                  for k in varying])


def settings_part(inp):
    runs = pd.read_csv(inp.runs)
    prov = yaml.safe_load(open(inp.provenance))
    cols = ["prov_version", "prov_git_revision", "prov_compiler", "prov_integrator"]
    text = "Code version (from the packing files' provenance):\n\n"
    text += table(["version", "git revision", "compiler", "integrator", "runs"],
                  [[*k, n] for k, n in runs.groupby(cols, dropna=False).size().items()])
    text += "\nRuns:\n\n"
    sweep = list(runs.columns[:list(runs.columns).index("d_um")])  # aggregatelib.run_table's swept keys
    text += table([*[f"`{k}`" for k in sweep], "d (µm)", "seed", "stop reason", "simulated time (s)",
                   "time step (s)", "steps", "threads", "wall time (s)", "state hash"],
                  [[*[fmt(r[k], 6) for k in sweep], fmt(r["d_um"]), r["seed"], r["prov_stop_reason"],
                    fmt(r["prov_simulated_time_s"]), fmt(r["prov_time_step_s"]), fmt(r["prov_steps"], 6), fmt(r["prov_threads"]),
                    fmt(r["prov_wall_time_s"]), f"`{r['prov_state_hash']}`"] for _, r in runs.iterrows()])
    scenes = {run: flatten(yaml.safe_load(p.get("scene_resolved") or "{}") or {})
              for run, p in prov.items()}
    first_run = min(scenes, key=runpaths.run_of)
    text += "\nScene keys that differ between runs, by size (where the seeds of a size differ, "
    text += "their values in seed order):\n\n" + varying_keys_table(scenes)
    text += f"\nResolved scene of `{first_run}` (every key, autos filled in by packsim):\n\n```yaml\n"
    text += (prov[first_run].get("scene_resolved") or "(not recorded)").rstrip() + "\n```\n"
    return text


def render(inp, out, params):
    """The report's text: the template with every {{part}} filled."""
    check = pd.read_csv(inp.check_csv)
    parts = {
        "study_name": params.study_name,
        "study_file": inp.study,
        "description": " ".join(str(params.description).split()),
        "statement": checklib.statement(check),
        "check": open(inp.check_md).read(),
        "table2": open(inp.table2).read(),
        "fits": fits_part(inp),
        "figures": figures_part(inp, out),
        "tradeoff": optional_part(inp, out),
        "settings": settings_part(inp),
    }
    text = open(inp.template).read()
    if not parts["tradeoff"]:  # a study without optional sections: not even an empty line
        text = text.replace("{{tradeoff}}\n\n", "")
    for key, value in parts.items():
        text = text.replace("{{" + key + "}}", value.strip() if "\n" not in value else value.rstrip())
    return text


def main(smk):
    sys.stderr = open(smk.log[0], "w")
    text = render(smk.input, smk.output, smk.params)
    with open(smk.output.report, "w") as fh:
        fh.write(text)


if "snakemake" in globals():
    main(snakemake)  # noqa: F821  (defined by Snakemake's script: directive)
