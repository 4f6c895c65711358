# Helpers shared by all rule files - the study, its grid as a Paramspace, the paths.
# Functions only (no rules), so the rules stay free of lambdas and string arithmetic.
import shlex
import sys
from pathlib import Path

import pandas as pd
from snakemake.exceptions import WorkflowError
from snakemake.utils import Paramspace, validate

sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))
import studylib  # noqa: E402  (workflow/scripts/studylib.py)

STUDY_SCHEMA = str(Path(workflow.basedir) / "workflow" / "schemas" / "study.schema.yaml")

# Workflow-level settings (not science): which study, and where the tools are.
config.setdefault("study", "studies/quick.yaml")
config.setdefault("packsim", "build/engine/packsim")
config.setdefault("packstat", "build/analysis/packstat")

try:
    STUDY = studylib.load_study(config["study"], STUDY_SCHEMA)
except studylib.StudyError as err:
    raise WorkflowError(str(err)) from None
validate(STUDY, schema=STUDY_SCHEMA)

PACKSIM = config["packsim"]
PACKSTAT = config["packstat"]
RESULTS = f"results/{STUDY['name']}"
LOGS = f"{RESULTS}/logs"
BENCHMARKS = f"{RESULTS}/benchmarks"
REPORT_DIR = f"paper/generated/{STUDY['name']}"

# The full grid of runs: d_um~<size>/seed~<seed>.
RUNS = Paramspace(
    pd.DataFrame(
        [
            (studylib.format_size(d), str(s))
            for d in STUDY["grid"]["diameters_um"]
            for s in STUDY["grid"]["seeds"]
        ],
        columns=["d_um", "seed"],
    )
)
RUN = RUNS.wildcard_pattern


wildcard_constraints:
    d_um="[0-9.]+",
    seed="[0-9]+",


def tool_sources(part):
    """C++ sources a tool is built from: editing one rebuilds the tool (and what it made)."""
    files = []
    for pattern in ("**/*.cpp", "**/*.hpp", "**/*.h"):
        files += Path(part).glob(pattern)
    files += Path("cmake").glob("*.in")
    return sorted(str(f) for f in files)


def packstat_build_order():
    """packstat is built after packsim when both come from build/ (one ninja at a time)."""
    if PACKSIM == "build/engine/packsim":
        return ancient("build/engine/packsim")
    return []


def run_file(name):
    """One file per run, all runs: e.g. run_file('packing.h5')."""
    return expand(f"{RESULTS}/runs/{{run}}/{name}", run=RUNS.instance_patterns)


def run_path(d_um, seed, name):
    return f"{RESULTS}/runs/d_um~{studylib.format_size(d_um)}/seed~{seed}/{name}"


def simulate_sets(wildcards):
    """packsim --set options of one run: size, seed, then the study's overrides."""
    args = studylib.set_arguments(STUDY, wildcards.d_um, wildcards.seed)
    return " ".join(f"--set {shlex.quote(a)}" for a in args)


def packstat_options(wildcards):
    return " ".join(shlex.quote(a) for a in studylib.analysis_arguments(STUDY))


def figure_files(name):
    return [f"{RESULTS}/figures/{name}.png", f"{RESULTS}/figures/{name}.pdf"]


def wanted_figures():
    return list(STUDY["figures"]["wanted"])


def snapshot_packing():
    """The run Fig. 2 shows: the study's choice, else the largest size and first seed."""
    snap = STUDY["figures"].get("snapshots", {})
    d_um = snap.get("d_um", max(STUDY["grid"]["diameters_um"]))
    seed = snap.get("seed", STUDY["grid"]["seeds"][0])
    return run_path(d_um, seed, "packing.h5")


def network_analyses():
    """The analysis folders whose contact networks Fig. 3 shows."""
    net = STUDY["figures"].get("contact_network", {})
    sizes = net.get("diameters_um", sorted(STUDY["grid"]["diameters_um"], reverse=True))
    seed = net.get("seed", STUDY["grid"]["seeds"][0])
    return [run_path(d, seed, "analysis") for d in sizes]


def reference_checks():
    return STUDY["reference"]["checks"]


def report_figures():
    return [f"{RESULTS}/figures/{name}.png" for name in wanted_figures()]


def final_outputs():
    """Everything `rule all` asks for."""
    out = [f"{RESULTS}/aggregate/summary_by_size.csv", f"{RESULTS}/tables/table2.md"]
    out += [f"{RESULTS}/fits/eq10.csv", f"{RESULTS}/fits/eq13.csv"]
    for name in wanted_figures():
        out += figure_files(name)
    out += [f"{REPORT_DIR}/report.md", f"{RESULTS}/check/passed.txt"]
    return out
