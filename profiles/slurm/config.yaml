# SLURM profile, Snakemake 7's own executor (--slurm, Snakemake >= 7.19):
#   snakemake --profile profiles/slurm --config study=studies/table2.yaml
# Edit the account and partition below for your cluster. Building the tools and every
# small rule (aggregate, fits, figures, report, check) run on the submitting host
# (localrules in the Snakefile and below); only simulations and analyses are submitted.
# threads -> --cpus-per-task, mem_mb -> --mem, runtime (minutes) -> --time.
slurm: true
jobs: 100
latency-wait: 60
rerun-incomplete: true
printshellcmds: true
show-failed-logs: true
default-resources:
  - slurm_account=CHANGE_ME
  - slurm_partition=CHANGE_ME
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
  # Fine particles need many more (smaller) steps: 1 µm runs are the long ones.
  - simulate_packing:mem_mb=4000
  - simulate_packing:runtime=2880
  - simulate_packing_finest:mem_mb=4000
  - simulate_packing_finest:runtime=2880
  - analyse_packing:mem_mb=2000
  - analyse_packing:runtime=30
