# packstat: porosity, g(r), P(theta), coordination, force ratios of one packing.


rule analyse_packing:
    input:
        packing=f"{RESULTS}/runs/{RUN}/packing.h5",
        packstat=PACKSTAT,
    output:
        directory(f"{RESULTS}/runs/{RUN}/analysis"),
    params:
        options=packstat_options,
    log:
        f"{LOGS}/runs/{RUN}/analyse.log",
    benchmark:
        f"{BENCHMARKS}/runs/{RUN}/analyse.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=30,
        slurm_extra=slurm_job_name,
    conda:
        "../envs/build.yaml"
    shell:
        "{input.packstat} {input.packing} -o {output} {params.options} > {log} 2>&1"
