# The one-factor-at-a-time sensitivity (studies with a `sensitivity` section, e.g.
# studies/sensitivity.yaml): every variant and every measurement choice against the baseline
# (the study's reference variant), with standard errors, and the dot chart.
# Requested by `rule all` only for such studies (sensitivity_outputs in common.smk).
localrules:
    tabulate_sensitivity,
    plot_fig_sensitivity,


rule tabulate_sensitivity:
    input:
        tradeoff=f"{RESULTS}/tradeoff/tradeoff.csv",
        baseline_analyses=run_file("analysis"),
        reference="paper/reference/table2.csv",
    output:
        csv=f"{RESULTS}/sensitivity/sensitivity.csv",
        md=f"{RESULTS}/sensitivity/sensitivity.md",
    params:
        analysis=STUDY["analysis"],
    log:
        f"{LOGS}/sensitivity/tabulate_sensitivity.log",
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/tabulate_sensitivity.py"


rule plot_fig_sensitivity:
    input:
        csv=f"{RESULTS}/sensitivity/sensitivity.csv",
    output:
        png=f"{RESULTS}/figures/fig_sensitivity.png",
        pdf=f"{RESULTS}/figures/fig_sensitivity.pdf",
    log:
        f"{LOGS}/figures/fig_sensitivity.log",
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig_sensitivity.py"
