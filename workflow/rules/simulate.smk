# One DEM packing per grid point: packsim writes packing.h5 and packing.vtp beside it.
# Threads come from the profile (set-threads), never from the study.
# A killed run resumes: packsim keeps packing.h5.ckpt (every run.checkpoint_interval_wall_s,
# and on SIGTERM/SIGINT, exit 4) and `--resume` continues from it when it exists, with the
# same bits as an uninterrupted run; it removes it once packing.h5 is complete. The
# checkpoint is deliberately not an output: Snakemake deletes the outputs of a failed job,
# and must leave the checkpoint. A checkpoint from another scene or packsim build is refused
# (exit 2, the message names it): delete it to start over.
# workflow/scripts/run_packsim.py runs packsim: its output to the log, a progress line per run
# on the terminal every `progress_interval_s` (config), SIGINT/SIGTERM passed on to packsim, and a
# finished run kept (OUT.h5.done) so that a job Snakemake lost track of is not simulated again.


rule simulate_packing:
    input:
        scene=STUDY["scene"],
        packsim=PACKSIM,
    output:
        packing=f"{RESULTS}/runs/{RUN}/packing.h5",
        vtp=f"{RESULTS}/runs/{RUN}/packing.vtp",
    params:
        sets=simulate_sets,
        label=simulate_label,
    log:
        f"{LOGS}/runs/{RUN}/simulate.log",
    benchmark:
        f"{BENCHMARKS}/runs/{RUN}/simulate.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=simulate_runtime,
        slurm_extra=slurm_job_name,
    conda:
        "../envs/build.yaml"
    shell:
        "workflow/scripts/run_packsim.py --label {params.label} --log {log} --"
        " {input.packsim} run {input.scene} -o {output.packing} {params.sets}"
        " --threads {threads} --resume"


# The finest size's runs are by far the dearest (table2_recommended: the 1 µm runs take ≈ 40 %
# of a seed's CPU time), and Snakemake starts ready jobs of equal priority in no particular
# order: a fine run started last leaves the other cores idle at the end of a study. Priority
# is a property of a rule, so the finest size gets the same rule under another name, with a
# higher priority, and ruleorder prefers it where both match. The profiles set its threads
# and resources beside simulate_packing's (profiles/*/config.yaml): keep them equal.
FINEST_D_UM = min((row[1] for row in studylib.run_grid(STUDY)), key=float)


use rule simulate_packing as simulate_packing_finest with:
    priority: 1
    wildcard_constraints:
        d_um=re.escape(FINEST_D_UM),


ruleorder: simulate_packing_finest > simulate_packing
