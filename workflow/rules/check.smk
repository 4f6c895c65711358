# The reference check. compare_reference always writes the table (the report quotes it);
# check_reference then fails the workflow on a breach. It waits for the report, so a failed
# check still leaves the report, with its plain statement of the disagreement, to read.
# Light rules: on a cluster they run on the submitting host.
localrules:
    compare_reference,
    check_reference,


rule compare_reference:
    input:
        by_size=f"{RESULTS}/aggregate/summary_by_size.csv",
        runs=f"{RESULTS}/aggregate/runs.csv",
        table2="paper/reference/table2.csv",
        coarse="paper/reference/coarse_limits.csv",
    output:
        csv=f"{RESULTS}/check/check.csv",
        md=f"{RESULTS}/check/check.md",
    params:
        checks=reference_checks(),
        require_settled=STUDY["reference"]["require_settled"],
        require_all=STUDY["reference"]["require_all"],
        seeds_by_size=reference_seed_counts(),
        sweep=SWEEP_KEYS,
        scene_values=sweep_scene_values(),
    log:
        f"{LOGS}/check/compare_reference.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/compare_reference.py"


rule check_reference:
    input:
        csv=f"{RESULTS}/check/check.csv",
        md=f"{RESULTS}/check/check.md",
        report=f"{REPORT_DIR}/report.md",
    output:
        f"{RESULTS}/check/passed.txt",
    log:
        f"{LOGS}/check/check_reference.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/check_reference.py"
