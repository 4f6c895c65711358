# Fine-particle packing (Yang, Zou & Yu, PRE 62, 3900, 2000): from a study YAML to packings,
# their analysis, Table II, Figs. 2-12, the report and the check against the paper.
#
#   snakemake -c all                                  # the full reproduction (table2_recommended)
#   snakemake -c all --config study=studies/quick.yaml   # the quick study (CI's)
#
# See docs/workflow.md. The study file is validated before any job is scheduled.
from snakemake.utils import min_version

min_version("7.21")


include: "workflow/rules/common.smk"
include: "workflow/rules/build.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/aggregate.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/check.smk"
include: "workflow/rules/tradeoff.smk"
include: "workflow/rules/sensitivity.smk"


localrules:
    all,
    build_packsim,
    build_packstat,


rule all:
    input:
        final_outputs(),
    default_target: True
