#!/usr/bin/env bash
# Runs the LIGGGHTS coarse-scene deck (in.coarse_1000um) on one core and prints the timing.
#
#   bench/liggghts/run_liggghts.sh [-o OUTDIR] [-n STEPS] [-c CHUNK]
#   bench/liggghts/run_liggghts.sh -w WINDOWS [-o OUTDIR]
#
# OUTDIR (default results/bench/liggghts under the repository root) receives log.liggghts,
# initial.dump, final.dump and summary.txt. STEPS (default 400000 = 0.28 s simulated, the
# rest time of this scene in LIGGGHTS, bench/liggghts/README.md) are run in chunks of CHUNK (default 50000)
# so that the cost of the free fall and of the formed bed can be told apart.
#
# The last line of stdout is machine-readable, space-separated key=value pairs, first
#   liggghts_ns_per_particle_step=<ns>   (summed LIGGGHTS loop time / (steps * particles))
# then wall time, steps, particles, the cost per particle-step of the second half of the
# run (the bed formed), and the final porosity of the central slab.
#
# -w WINDOWS: run WINDOWS of packsim's rest windows (5 sqrt(d/g) = 72 117 steps of 7e-7 s
# each, one chunk each) and apply packsim's rest criterion at the end of every one
# (rest_step.py): the line then also has liggghts_rest_window, liggghts_rest_steps and
# liggghts_rest_loop_s, the LIGGGHTS run to the same definition of "at rest" as packsim's.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
out="$repo/results/bench/liggghts"
steps=400000
chunk=50000
windows=0
while getopts "o:n:c:w:h" opt; do
  case $opt in
    o) out=$OPTARG ;;
    n) steps=$OPTARG ;;
    c) chunk=$OPTARG ;;
    w) windows=$OPTARG ;;
    h) sed -n '2,21p' "$0"; exit 0 ;;
    *) exit 2 ;;
  esac
done
if (( windows > 0 )); then
  # packsim's window (engine/README.md, end.window_s: auto) in steps of 7e-7 s, rounded as
  # packsim rounds it.
  chunk=$(awk 'BEGIN { printf "%d", 5 * sqrt(1e-3 / 9.81) / 7e-7 + 0.5 }')
  steps=$(( windows * chunk ))
fi
if (( steps % chunk != 0 )); then
  echo "run_liggghts.sh: steps ($steps) must be a multiple of chunk ($chunk)" >&2
  exit 2
fi
command -v liggghts >/dev/null || { echo "run_liggghts.sh: liggghts not found (apt-get install liggghts)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)

# One core: one MPI rank (the Debian binary runs serially without mpirun), no threads.
export OMP_NUM_THREADS=1
t0=$(date +%s.%N)
(cd "$out" && liggghts -in "$here/in.coarse_1000um" -var nsteps "$steps" -var chunk "$chunk" \
   -var dumpfile final.dump -var windows $(( windows > 0 ? 1 : 0 )) -log log.liggghts -nocite > screen.txt)
# (-screen none crashes LIGGGHTS 3.8 in Region::reset_random, which prints to the screen.)
t1=$(date +%s.%N)

# "Loop time of T on 1 procs for S steps with N atoms": the first is the 1-step insertion
# run, then the chunks, then the 0-step dump run.
# (In windows mode each chunk is followed by a 0-step run that writes its dump.)
read -r loop_s run_steps natoms bed_loop_s bed_steps < <(awk -v nchunks=$((steps / chunk)) -v chunk=$chunk '
  /^Loop time of/ {
    t = $4; s = $9; n = $12
    if (s > 0) { T += t; S += s; N = n }
    if (s == chunk && ++c > nchunks / 2) { BT += t; BS += s }
  }
  END { printf "%.6f %d %d %.6f %d\n", T, S, N, BT, BS }' "$out/log.liggghts")
wall_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')

python3 "$here/analyse_dump.py" "$out/initial.dump" "$out/final.dump" > "$out/summary.txt"
{
  printf 'liggghts_version=%s\n' "$(cd "$out" && liggghts -h -log none 2>/dev/null | sed -n 's/^LIGGGHTS (Version \(.*\), compiled.*/\1/p' | tr ' ' '_')"
  printf 'loop_s=%.3f\nwall_s=%.3f\nsteps=%d\nparticles=%d\n' "$loop_s" "$wall_s" "$run_steps" "$natoms"
  printf 'bed_loop_s=%.3f\nbed_steps=%d\n' "$bed_loop_s" "$bed_steps"
} >> "$out/summary.txt"
cat "$out/summary.txt" >&2
porosity=$(sed -n 's/^final_porosity_central=//p' "$out/summary.txt")
ke=$(sed -n 's/^final_ke_per_particle_mgd=//p' "$out/summary.txt")

rest=""
if (( windows > 0 )); then
  rest=$(/usr/bin/python3 "$here/rest_step.py" "$out" --chunk "$chunk" 2> "$out/rest_windows.txt")
  cat "$out/rest_windows.txt" >&2
fi

awk -v loop="$loop_s" -v wall="$wall_s" -v steps="$run_steps" -v n="$natoms" \
    -v bloop="$bed_loop_s" -v bsteps="$bed_steps" -v ke="$ke" -v por="$porosity" 'BEGIN {
  printf "liggghts_ns_per_particle_step=%.1f liggghts_ns_per_particle_step_wall=%.1f", \
         1e9 * loop / (steps * n), 1e9 * wall / (steps * n)
  printf " liggghts_ns_per_particle_step_bed=%.1f", (bsteps > 0 ? 1e9 * bloop / (bsteps * n) : 0)
  printf " liggghts_wall_s=%.2f liggghts_loop_s=%.2f liggghts_steps=%d liggghts_particles=%d", \
         wall, loop, steps, n
  printf " liggghts_final_ke_per_particle_mgd=%s liggghts_porosity_central=%s", ke, por
}'
echo "${rest:+ $rest}"
