# SLURM profile, Snakemake 7's own executor (--slurm, Snakemake >= 7.19):
#   export SBATCH_ACCOUNT=myaccount SBATCH_PARTITION=mypartition   # your site; SBATCH_QOS too
#   snakemake --profile profiles/slurm --config study=studies/table2.yaml
# Site settings come from the environment, so this file stays as committed (an edit of it
# changes no build identity, but keeps it out of the way of updates): the account and the
# partition are read below from SBATCH_ACCOUNT and SBATCH_PARTITION (unset: Snakemake guesses
# the account from sacct and takes the default partition); sbatch itself reads SBATCH_QOS
# and its other SBATCH_* variables. Building the tools and every small rule (aggregate,
# fits, figures, report, check) run on the submitting host (localrules in the Snakefile and
# below); only simulations and analyses are submitted, named
# simulate|analyse_<study>_d<size>um_s<seed>. threads -> --cpus-per-task, mem_mb -> --mem,
# runtime (minutes) -> --time, per run from `packsim check` of its scene (docs/running.md).
# Job logs: .snakemake/slurm_logs/rule_<rule>/<jobid>.log; each run's own log under
# results/<study>/logs/runs/.
slurm: true
jobs: 100
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
# One failed job does not stop the others; a run stopped at its time limit wrote a checkpoint
# (SIGTERM) and its resubmission, with more time, continues from it.
keep-going: true
restart-times: 2
default-resources:
  - "slurm_account=__import__('os').environ.get('SBATCH_ACCOUNT', '')"
  - "slurm_partition=__import__('os').environ.get('SBATCH_PARTITION', '')"
  - mem_mb=1000
  - runtime=30
# One thread a run: a study is many independent runs, and at the paper's N = 1024 a second
# thread did not pay on the machine we measured (bench/run_bench.sh at 60164de, docs/measurements.md §6.5:
# 1000 µm 77.0 ns per particle-step on 1 thread, 142.8 on 2; 1 µm 268.5 and 295.6), so more
# cores per run would only hold cores other runs could use. For N >= 8192 try 2 (68.2 against
# 77.0 at 1000 µm, 292.8 against 405.2 at 1 µm), after a `packsim bench` on your nodes.
set-threads:
  - simulate_packing=1
  - simulate_packing_finest=1   # the same rule for the finest size (simulate.smk)
  - analyse_packing=1
set-resources:
  - simulate_packing:mem_mb=4000
  - simulate_packing_finest:mem_mb=4000
  - analyse_packing:mem_mb=2000
  - analyse_packing:runtime=30
