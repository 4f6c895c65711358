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
set-threads:
  - simulate_packing=4
  - simulate_packing_finest=4   # the same rule for the finest size (simulate.smk)
  - analyse_packing=1
set-resources:
  # Fine particles need many more (smaller) steps: 1 µm runs are the long ones.
  - simulate_packing:mem_mb=4000
  - simulate_packing:runtime=2880
  - simulate_packing_finest:mem_mb=4000
  - simulate_packing_finest:runtime=2880
  - analyse_packing:mem_mb=2000
  - analyse_packing:runtime=30
