# The speed/accuracy trade-off (studies with `variants`, e.g. studies/tradeoff.yaml): every
# variant against the reference variant, per size, and the error-against-cost figure.
# Requested by `rule all` only when the study has variants (tradeoff_outputs in common.smk).
# Light rules: on a cluster they run on the submitting host.
localrules:
    compare_variants,
    plot_fig_tradeoff,


rule compare_variants:
    input:
        analyses=variant_run_file("analysis"),
        packings=variant_run_file("packing.h5"),
    output:
        csv=f"{RESULTS}/tradeoff/tradeoff.csv",
        md=f"{RESULTS}/tradeoff/tradeoff.md",
    params:
        settings=tradeoff_settings,
    log:
        f"{LOGS}/tradeoff/compare_variants.log",
    benchmark:
        f"{BENCHMARKS}/tradeoff/compare_variants.tsv"
    conda:
        "../envs/python.yaml"
    script:
        "../scripts/compare_variants.py"


rule plot_fig_tradeoff:
    input:
        tradeoff=f"{RESULTS}/tradeoff/tradeoff.csv",
    output:
        png=f"{RESULTS}/figures/fig_tradeoff.png",
        pdf=f"{RESULTS}/figures/fig_tradeoff.pdf",
    params:
        settings=tradeoff_settings,
    log:
        f"{LOGS}/figures/fig_tradeoff.log",
    benchmark:
        f"{BENCHMARKS}/figures/fig_tradeoff.tsv"
    conda:
        "../envs/python.yaml"
    script:
        "../../figures/fig_tradeoff.py"
