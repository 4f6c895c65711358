"""TEST ONLY: stand-ins for the SLURM commands Snakemake 7.21's --slurm executor calls (sbatch,
sacct, sacctmgr, sinfo, srun, scancel), running every job at once on this machine, so that
profiles/slurm can be exercised without a cluster. sbatch records its arguments, one line
per job, in DIR/sbatch.log; a job's state is DIR/jobs/<id> (absent: RUNNING)."""
import stat
from pathlib import Path

SBATCH = r'''#!/bin/bash
# Runs --wrap's command in the background in -D, output to -o, the state to jobs/<id>.
state=@STATE@
echo "$*" >> "$state/sbatch.log"
id=$(( $(cat "$state/last_id" 2>/dev/null || echo 1000) + 1 ))  # Snakemake submits one at a time
echo $id > "$state/last_id"
out=; dir=.; wrap=
for a in "$@"; do
  case "$a" in --wrap=*) wrap=${a#--wrap=} ;; esac
done
while [ $# -gt 0 ]; do
  case "$1" in -o) out=$2; shift ;; -D) dir=$2; shift ;; esac
  shift
done
out=${out//%j/$id}
(cd "$dir" && SLURM_JOB_ID=$id bash -c "$wrap" > "$out" 2>&1
 if [ $? -eq 0 ]; then echo COMPLETED; else echo FAILED; fi > "$state/jobs/$id") &
echo "Submitted batch job $id"
'''

SACCT = r'''#!/bin/bash
# sacct -P -n --format=JobIdRaw,State -j ID  (the account query prints nothing)
state=@STATE@
id=${@: -1}
[[ "$*" == *JobIdRaw* ]] || exit 0
if [ -f "$state/jobs/$id" ]; then echo "$id|$(cat "$state/jobs/$id")"; else echo "$id|RUNNING"; fi
'''

SRUN = r'''#!/bin/bash
# srun -n1 --cpu-bind=q COMMAND...: the command, here
while [[ "$1" == -* ]]; do shift; done
exec "$@"
'''


def install(directory, accounts="acme"):
    """Write the stand-ins into DIRECTORY/bin; return (bin folder, state folder)."""
    bin_dir, state = Path(directory) / "bin", Path(directory) / "state"
    (state / "jobs").mkdir(parents=True)
    bin_dir.mkdir(parents=True)
    tools = {"sbatch": SBATCH, "sacct": SACCT, "srun": SRUN,
             "sacctmgr": f"#!/bin/bash\necho {accounts}\n",
             "sinfo": "#!/bin/bash\necho PARTITION; echo debug*\n",
             "scancel": "#!/bin/bash\nexit 0\n"}
    for name, text in tools.items():
        path = bin_dir / name
        path.write_text(text.replace("@STATE@", str(state)))
        path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return bin_dir, state
