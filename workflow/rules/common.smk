# Helpers shared by all rule files - the study, its grid of runs and their paths (runpaths.py).
# Functions only (no rules), so the rules stay free of lambdas and string arithmetic.
import functools
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

from snakemake.common import Mode
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

# workflow/scripts is the workflow's Python library (studylib, aggregatelib, runpaths, …): on
# the path of this process here, and through PYTHONPATH of every job's script (workflow/
# scripts/*.py and figures/*.py, which Snakemake runs in their own processes) and of the jobs
# a cluster runs. The one place a path is set; the scripts import their library plainly.
WORKFLOW_LIBRARY = str(Path(workflow.basedir) / "workflow" / "scripts")
sys.path.insert(0, WORKFLOW_LIBRARY)
os.environ.update(PYTHONPATH=os.pathsep.join(
    [WORKFLOW_LIBRARY] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p and p != WORKFLOW_LIBRARY]))
import runtimelib  # noqa: E402  (workflow/scripts/runtimelib.py)
import scenecheck  # noqa: E402  (workflow/scripts/scenecheck.py)
import studylib  # noqa: E402  (workflow/scripts/studylib.py)

STUDY_SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "study.schema.yaml")

# Workflow-level settings (not science): which study, and where the tools are. A plain
# `snakemake` runs the full reproduction; CI's quick study is --config study=studies/quick.yaml.
DEFAULT_STUDY = "studies/table2_recommended.yaml"
config.setdefault("study", DEFAULT_STUDY)
config.setdefault("packsim", "build/engine/packsim")
config.setdefault("packstat", "build/analysis/packstat")
config.setdefault("progress_interval_s", 30)  # seconds between a run's progress lines
# The wall time a cluster is asked for, per run (workflow/scripts/runtimelib.py): a cost per
# particle-step above the dearest measured on one core (1 µm, 268-296 ns, engine/README.md
# "Speed"), times a safety factor, within [min, max] minutes. Set them for your nodes.
config.setdefault("runtime_ns_per_particle_step", 400)
config.setdefault("runtime_safety", 2)
config.setdefault("runtime_min_minutes", 10)
config.setdefault("runtime_max_minutes", 2880)
# Extra sbatch options for every submitted job, after its --job-name (profiles/slurm; e.g.
# --config slurm_extra="--qos=long --constraint=avx2"): a rule's slurm_extra resource would
# replace the job names instead.
config.setdefault("slurm_extra", "")

try:
    STUDY = studylib.load_study(config["study"], STUDY_SCHEMA)
except studylib.StudyError as err:
    raise WorkflowError(str(err)) from None
validate(STUDY, schema=STUDY_SCHEMA)

# The progress interval reaches run_packsim.py through the environment, not params: a change
# of it must not make Snakemake rerun the simulations.
os.environ.update(FINEPACK_PROGRESS_INTERVAL_S=str(float(config["progress_interval_s"])))
PACKSIM = config["packsim"]
PACKSTAT = config["packstat"]
RESULTS = f"results/{STUDY['name']}"
LOGS = f"{RESULTS}/logs"
BENCHMARKS = f"{RESULTS}/benchmarks"
REPORT_DIR = f"paper/generated/{STUDY['name']}"

# The full grid of runs: d_um~<size>/seed~<seed>, or with variants (studies/tradeoff*.yaml)
# variant~<name>/d_um~<size>/seed~<seed>, or with swept scene keys (grid.sweep)
# <key>~<value>/.../d_um~<size>/seed~<seed>. A study without variants or sweeps keeps the old
# paths, so adding either to the format reran nothing. A variant may run at some sizes only.
HAS_VARIANTS = studylib.has_variants(STUDY)
REFERENCE_VARIANT = studylib.reference_variant(STUDY)  # None without variants
SWEEP_KEYS = studylib.sweep_keys(STUDY)
# A swept key's wildcard: its dotted name with "__" for the dots (wildcards are identifiers).
SWEEP_WILDCARDS = {key: key.replace(".", "__") for key in SWEEP_KEYS}
ALL_RUNS = studylib.runs(STUDY)
_VARIANT_PART = "variant~{variant}/" if HAS_VARIANTS else ""
_SWEEP_PART = "".join(f"{key}~{{{wc}}}/" for key, wc in SWEEP_WILDCARDS.items())
RUN = f"{_VARIANT_PART}{_SWEEP_PART}d_um~{{d_um}}/seed~{{seed}}"
RUN_SUBDIRS = [studylib.run_subdir(d, s, v, point) for v, point, d, s in ALL_RUNS]
# The runs of the reference variant (all runs without variants): Table II, Figs. 2-12, the
# fits and the check are made from these.
REFERENCE_RUN_LIST = [r for r in ALL_RUNS if r[0] == REFERENCE_VARIANT]
REFERENCE_RUN_SUBDIRS = [studylib.run_subdir(d, s, v, point) for v, point, d, s in REFERENCE_RUN_LIST]


wildcard_constraints:
    variant="[A-Za-z0-9_.+-]+",
    d_um="[0-9.]+",
    seed="[0-9]+",


workflow.global_wildcard_constraints(**{wc: "[A-Za-z0-9_.+-]+" for wc in SWEEP_WILDCARDS.values()})


def sweep_point(wildcards):
    """The swept (key, value) pairs of one run, the study's values from their spellings."""
    return tuple((key, studylib.sweep_value(STUDY, key, wildcards[wc])) for key, wc in SWEEP_WILDCARDS.items())


def sweep_scene_values():
    """{key: value} the swept keys have in the study's scene (with overrides) at each size,
    {size: {...}}: the point the paper's Table II values and the check apply to."""
    return {studylib.format_size(d): {k: studylib.scene_value(STUDY, k, d) for k in SWEEP_KEYS}
            for d in STUDY["grid"]["diameters_um"]} if SWEEP_KEYS else {}


def finite_size_scene():
    """{size: {key: value}} of the scene (with overrides) for the finite-size report: the box
    width and the particle count where a study does not sweep them, and the initial porosity
    that gives the column's height (params: a change reruns the report)."""
    keys = ("box.width_diameters", "particles.count", "initial.porosity")
    return {studylib.format_size(d): {k: studylib.scene_value(STUDY, k, d) for k in keys}
            for d in STUDY["grid"]["diameters_um"]}


def tool_sources(*parts):
    """C++ sources a tool is built from: editing one rebuilds the tool (and what it made)."""
    files = []
    for part in parts:
        for pattern in ("**/*.cpp", "**/*.hpp", "**/*.h"):
            files += Path(part).glob(pattern)
    files += Path("cmake").glob("*.in")
    return sorted(str(f) for f in files)


# packsim is built from engine/; packstat from analysis/ and from engine/ too: it compiles the
# engine's file seal (analysis/CMakeLists.txt) and reads its headers. An engine edit reruns
# every simulation, so every analysis is redone then anyway: counting all of engine/ costs
# nothing and cannot miss a file a later edit of analysis/CMakeLists.txt shares.
PACKSIM_SOURCES = tool_sources("engine")
PACKSTAT_SOURCES = tool_sources("analysis", "engine")


def run_file(name):
    """One file per run of the reference variant (all runs without variants):
    e.g. run_file('packing.h5'). What Table II, the figures and the check read."""
    return expand(f"{RESULTS}/runs/{{run}}/{name}", run=REFERENCE_RUN_SUBDIRS)


def variant_run_file(name):
    """One file per run of every variant (the trade-off comparison reads them all)."""
    return expand(f"{RESULTS}/runs/{{run}}/{name}", run=RUN_SUBDIRS)


def run_path(d_um, seed, name):
    """A file of one run of the reference variant; in a study with grid.sweep, the run at
    the scene's own values of the swept keys where there is one, else the first point."""
    points = [p for v, p, d, s in REFERENCE_RUN_LIST
              if float(d) == float(d_um) and int(s) == int(seed)] or [()]
    scene = sweep_scene_values().get(studylib.format_size(d_um), {})
    at_scene = [p for p in points if all(studylib.same_value(v, scene.get(k)) for k, v in p)]
    point = (at_scene or points)[0]
    return f"{RESULTS}/runs/{studylib.run_subdir(d_um, seed, REFERENCE_VARIANT, point)}/{name}"


def run_arguments(wildcards):
    return studylib.set_arguments(STUDY, wildcards.d_um, wildcards.seed, wildcards.get("variant"),
                                  sweep_point(wildcards))


def simulate_sets(wildcards):
    """packsim --set options of one run: size, seed, the study's overrides, the variant's,
    the swept values."""
    return " ".join(f"--set {shlex.quote(a)}" for a in run_arguments(wildcards))


def simulate_label(wildcards):
    """How a run is named in its progress lines: size, seed (and variant, swept values)."""
    label = f"d = {wildcards.d_um} µm, seed {wildcards.seed}"
    if SWEEP_KEYS:
        swept = ", ".join(f"{key} = {wildcards[wc]}" for key, wc in SWEEP_WILDCARDS.items())
        label = f"{swept}, {label}"
    if wildcards.get("variant"):
        label = f"{wildcards.variant}: {label}"
    return shlex.quote(label)


@functools.lru_cache(maxsize=None)
def _packsim_check(packsim, args):
    cmd = [packsim, "check", STUDY["scene"]] + [x for a in args for x in ("--set", a)]
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout


def simulate_runtime(wildcards, input, attempt):
    """Minutes of wall time for one run on a cluster (SLURM --time), from packsim check of
    its scene; each further attempt asks for more (a resubmitted run resumes its checkpoint).
    Before packsim is built (a fresh clone, a dry run), the most a run may ask for: Snakemake
    evaluates resources again when a job is ready to start, by then with packsim built, so
    only a dry run shows this placeholder. (Snakemake 7.21 cannot schedule the <TBD> that a
    missing input file would give: "Cannot parse runtime value".)"""
    if not Path(input.packsim).is_file():
        return attempt * int(config["runtime_max_minutes"])
    args = run_arguments(wildcards)
    try:
        text = _packsim_check(input.packsim, tuple(a for a in args if not a.startswith("run.seed=")))
    except subprocess.CalledProcessError:  # e.g. a key only the rebuilt packsim knows: ask the most
        return attempt * int(config["runtime_max_minutes"])
    return attempt * runtimelib.minutes(
        text, float(config["runtime_ns_per_particle_step"]), float(config["runtime_safety"]),
        int(config["runtime_min_minutes"]), int(config["runtime_max_minutes"]))


def slurm_job_name(wildcards, rulename):
    """sbatch options naming a job by rule, study, size and seed (Snakemake 7.21's --slurm
    names every job snakejob_<rule>_<n>; sbatch takes the last --job-name it is given)."""
    variant = f"_{wildcards.variant}" if wildcards.get("variant") else ""
    variant += "".join(f"_{key.split('.')[-1]}{wildcards[wc]}" for key, wc in SWEEP_WILDCARDS.items())
    step = rulename.replace("_packing", "").replace("_finest", "")
    name = f"--job-name={step}_{STUDY['name']}{variant}_d{wildcards.d_um}um_s{wildcards.seed}"
    return f"{name} {config['slurm_extra']}".strip()


def packstat_options(wildcards):
    return " ".join(shlex.quote(a) for a in studylib.analysis_arguments(STUDY))


def figure_files(name):
    return [f"{RESULTS}/figures/{name}.png", f"{RESULTS}/figures/{name}.pdf"]


def wanted_figures():
    return list(STUDY["figures"]["wanted"])


def reference_sizes():
    """Sizes the reference variant runs at (every size of the grid without variants)."""
    if not HAS_VARIANTS:
        return list(STUDY["grid"]["diameters_um"])
    return studylib.variant_sizes(STUDY, REFERENCE_VARIANT)


def reference_seed_counts():
    """{size: number of seeds} of the runs the check reads (with grid.sweep: those at the
    scene's values of the swept keys): a size short of one fails it."""
    scene = sweep_scene_values()
    counts = {}
    for _, point, d_um, _ in REFERENCE_RUN_LIST:
        at = scene.get(studylib.format_size(d_um), {})
        if all(studylib.same_value(v, at.get(k)) for k, v in point):
            counts[float(d_um)] = counts.get(float(d_um), 0) + 1
    return counts


def snapshot_packing():
    """The run Fig. 2 shows: the study's choice, else the largest size and first seed."""
    snap = STUDY["figures"].get("snapshots", {})
    d_um = snap.get("d_um", max(reference_sizes()))
    seed = snap.get("seed", studylib.seeds_for(STUDY, d_um)[0])
    return run_path(d_um, seed, "packing.h5")


def network_analyses():
    """The analysis folders whose contact networks Fig. 3 shows."""
    net = STUDY["figures"].get("contact_network", {})
    sizes = net.get("diameters_um", sorted(reference_sizes(), reverse=True))
    return [run_path(d, net.get("seed", studylib.seeds_for(STUDY, d)[0]), "analysis") for d in sizes]


def reference_checks():
    return STUDY["reference"]["checks"]


def report_figures():
    return [f"{RESULTS}/figures/{name}.png" for name in wanted_figures()]


def network_packings():
    """The packings of the analyses Fig. 3 shows (their box gives the sample sphere's centre)."""
    return [str(Path(a).parent / "packing.h5") for a in network_analyses()]


def figure_caption_file(name):
    """A figure's caption (reST): shown by the Markdown report and by `snakemake --report`."""
    return f"workflow/report/{name}.rst"


def figure_caption(wildcards):
    return " ".join(Path(figure_caption_file(wildcards.figure)).read_text().split())


def figure_input(wildcards):
    """The inputs of one row of figures.smk's FIGURES table, by name."""
    return FIGURES[wildcards.figure]["input"]


def figure_settings(wildcards):
    return FIGURES[wildcards.figure].get("settings", {})


# The sections of the studies of swept keys, each with its figure (shown there, not again under
# Figures): the force-ratio finding where figures.wanted has fig_force_ratio, the size
# distribution's where it has fig_size_distribution, the finite size's where it has
# fig_finite_size (rules in aggregate.smk).
STUDY_SECTIONS = {
    "fig_force_ratio": {"force_ratio_md": f"{RESULTS}/force_ratio/collapse.md",
                        "force_ratio_png": f"{RESULTS}/figures/fig_force_ratio.png"},
    "fig_size_distribution": {"size_distribution_md": f"{RESULTS}/size_distribution/size_distribution.md",
                              "size_distribution_png": f"{RESULTS}/figures/fig_size_distribution.png"},
    "fig_finite_size": {"finite_size_md": f"{RESULTS}/finite_size/finite_size.md",
                        "finite_size_png": f"{RESULTS}/figures/fig_finite_size.png"},
}


def report_sections(wildcards):
    """The report's optional sections' inputs by name: the trade-off's Markdown and figure for
    a study with variants, the sensitivity's too for a study with `sensitivity`; a study of
    swept keys' own (STUDY_SECTIONS) where its figures.wanted names their figure; none otherwise."""
    parts = {}
    for figure in wanted_figures():
        parts.update(STUDY_SECTIONS.get(figure, {}))
    if HAS_VARIANTS:
        parts.update(tradeoff_md=f"{RESULTS}/tradeoff/tradeoff.md",
                     tradeoff_png=f"{RESULTS}/figures/fig_tradeoff.png")
        if STUDY.get("sensitivity"):
            parts.update(sensitivity_md=f"{RESULTS}/sensitivity/sensitivity.md",
                         sensitivity_png=f"{RESULTS}/figures/fig_sensitivity.png")
    return parts


def grid_seeds():
    """The grid's seeds: one list, or {size: seeds} when grid.seeds_by_size is used."""
    if not STUDY["grid"]["seeds_by_size"]:
        return STUDY["grid"]["seeds"]
    return {studylib.format_size(d): studylib.seeds_for(STUDY, d) for d in STUDY["grid"]["diameters_um"]}


def tradeoff_settings(wildcards):
    """What compare_variants needs to know of the variants (params: a change reruns it)."""
    t = STUDY["tradeoff"]
    variants = [{**{k: v.get(k) for k in ("name", "knob", "value", "default", "candidate", "note",
                                          "set")},
                 "sizes": studylib.variant_sizes(STUDY, v["name"])} for v in STUDY["variants"]]
    return {"reference": t["reference"], "baseline": t.get("baseline"),
            "thresholds": t["thresholds"], "rdf_range_d": t["rdf_range_d"],
            "contact_separation": STUDY["analysis"]["contact_separation"],
            "sizes": STUDY["grid"]["diameters_um"], "seeds": grid_seeds(),
            "overrides": STUDY["overrides"], "variants": variants}


def tradeoff_outputs():
    """The trade-off table, its Markdown and figure (studies with variants only)."""
    if not HAS_VARIANTS:
        return []
    return [f"{RESULTS}/tradeoff/tradeoff.csv", f"{RESULTS}/tradeoff/tradeoff.md",
            *figure_files("fig_tradeoff")]


def sensitivity_outputs():
    """The sensitivity table, its Markdown and figure (studies with `sensitivity` only)."""
    if not STUDY.get("sensitivity"):
        return []
    return [f"{RESULTS}/sensitivity/sensitivity.csv", f"{RESULTS}/sensitivity/sensitivity.md",
            *figure_files("fig_sensitivity")]


def check_required():
    """The check's passed.txt is asked for unless a study with variants or swept scene keys
    checks nothing against the paper (a trade-off study compares its variants, a sweep asks
    a question of its own; an empty check list in any other study still fails, as before)."""
    return not (HAS_VARIANTS or SWEEP_KEYS) or bool(STUDY["reference"]["checks"])


def final_outputs():
    """Everything `rule all` asks for."""
    out = [f"{RESULTS}/aggregate/summary_by_size.csv", f"{RESULTS}/tables/table2.md"]
    out += [f"{RESULTS}/fits/eq10.csv", f"{RESULTS}/fits/eq13.csv"]
    for name in wanted_figures():
        out += figure_files(name)
    out += tradeoff_outputs()
    out += sensitivity_outputs()
    out += [f"{REPORT_DIR}/report.md"]
    if check_required():
        out += [f"{RESULTS}/check/passed.txt"]
    return out


def check_overrides():
    """Every scene override of the study through `packsim check` before any job (all bad keys
    at once). Jobs that re-read the Snakefile (cluster jobs) do not check again; without a
    packsim that is current, the check is left to the first simulation, and a note says so."""
    if workflow.mode != Mode.default:
        return
    packsim = Path(PACKSIM)
    if not packsim.is_file():
        print(f"Scene overrides not checked before scheduling: {PACKSIM} is not built yet "
              "(each simulation checks its own).", file=sys.stderr)
        return
    if PACKSIM == "build/engine/packsim" and any(
            Path(s).stat().st_mtime > packsim.stat().st_mtime for s in PACKSIM_SOURCES):
        print(f"Scene overrides not checked before scheduling: {PACKSIM} is older than its "
              "sources and is rebuilt first (each simulation checks its own).", file=sys.stderr)
        return
    errors = scenecheck.study_errors(str(packsim), STUDY)
    if errors:
        raise WorkflowError(f"study {config['study']}: packsim check refuses its scene settings "
                            "(overrides, overrides_by_size, variants, grid.sweep):\n  " + "\n  ".join(errors))


check_overrides()
