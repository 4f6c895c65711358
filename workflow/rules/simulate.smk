# One DEM packing per grid point: packsim writes packing.h5 and packing.vtp beside it.
# Threads come from the profile (set-threads), never from the study.


rule simulate_packing:
    input:
        scene=STUDY["scene"],
        packsim=PACKSIM,
    output:
        packing=f"{RESULTS}/runs/{RUN}/packing.h5",
        vtp=f"{RESULTS}/runs/{RUN}/packing.vtp",
    params:
        sets=simulate_sets,
    log:
        f"{LOGS}/runs/{RUN}/simulate.log",
    benchmark:
        f"{BENCHMARKS}/runs/{RUN}/simulate.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=720,
    conda:
        "../envs/build.yaml"
    shell:
        "{input.packsim} run {input.scene} -o {output.packing} {params.sets}"
        " --threads {threads} > {log} 2>&1"
