# Local default profile (Snakemake 7):
#   snakemake --profile profiles/local                                    # the full reproduction
#   snakemake --profile profiles/local --config study=studies/quick.yaml  # the quick study
# Threads per job come from here, never from a study. N = 1024 packings parallelise better
# across runs than inside one, so each run gets one thread and runs share the cores.
cores: all
# The terminal keeps to progress: each run's progress lines (workflow/scripts/run_packsim.py),
# Snakemake's "n of m steps done", warnings, errors with the failed job's log, and run.sh's
# closing lines. Each job's inputs, outputs and command are in its log and in .snakemake/log/
# (drop `quiet` to see them on the terminal, or add --printshellcmds).
quiet: [rules]
rerun-incomplete: true
show-failed-logs: true
set-threads:
  - simulate_packing=1
  - simulate_packing_finest=1   # the same rule for the finest size (simulate.smk)
  - analyse_packing=1
set-resources:
  - simulate_packing:mem_mb=2000
  - simulate_packing_finest:mem_mb=2000
  - analyse_packing:mem_mb=1000
