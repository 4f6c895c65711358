#!/usr/bin/env bash
# Whole settling runs of two packsim builds, alternated: a coarse scene (1000 µm, explicit,
# van der Waals off) and a fine one (5 µm, implicit dashpot, conjugate gradients, factor 0.2),
# each from its initial column until the rest criterion stops it, so that the falling,
# colliding and resting phases are all timed. Prints each run's wall time and state hash, then
# per scene the median wall times, their ratio (after / before) and both hashes side by side.
# A change to the step that leaves the physics alone must print equal hashes.
#
#   bench/whole_run.sh [-r REPEATS] [-c CPU] [-n N] [-m M] BEFORE AFTER
#
# BEFORE, AFTER: packsim binaries. -r: alternations (default 3; order ABBA... so that a drift
# in the machine's speed does not favour one side). -c CPU: pin every run (taskset -c CPU; on a
# shared machine pin both sides to the same CPU). -n: particles of the coarse scene (default
# 256), -m: of the fine one (default 128), both in a 5 d box: a run of each takes a few
# seconds to about half a minute on one core of the development VM.
# Wall time = packsim's step loop (its summary line), not start-up.
set -euo pipefail
repeats=3 cpu="" n=256 m=128
while getopts "r:c:n:m:" opt; do
  case $opt in
    r) repeats=$OPTARG ;;
    c) cpu=$OPTARG ;;
    n) n=$OPTARG ;;
    m) m=$OPTARG ;;
    *) echo "usage: $0 [-r REPEATS] [-c CPU] [-n N] [-m M] BEFORE AFTER" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if (( $# != 2 )); then echo "usage: $0 [-r REPEATS] [-c CPU] [-n N] [-m M] BEFORE AFTER" >&2; exit 2; fi
before=$1 after=$2
for b in "$before" "$after"; do [[ -x $b ]] || { echo "whole_run: not an executable: $b" >&2; exit 2; }; done
scene=$(cd "$(dirname "$0")/.." && pwd)/scenes/paper.yaml
pin=(); [[ -n $cpu ]] && pin=(taskset -c "$cpu")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

common=(--set box.width_diameters=5 --threads 1 --quiet)
coarse=(--set particles.count="$n" --set particles.diameter_m=1e-3 --set forces.particle.van_der_waals=false
        --set forces.floor.van_der_waals=false)
fine=(--set particles.count="$m" --set particles.diameter_m=5e-6 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2)

declare -A walls hash steps
# run SIDE SCENE: one whole run; records its wall time (s), steps and state hash.
run() {
  local side=$1 name=$2 bin line w h s
  bin=$before; [[ $side == after ]] && bin=$after
  local -n extra=$name
  line=$("${pin[@]}" "$bin" run "$scene" "${common[@]}" "${extra[@]}" -o "$work/$side-$name.h5")
  w=$(sed -n 's/.* \([0-9.]*\) s wall.*/\1/p' <<< "$line")
  s=$(sed -n 's/.* after \([0-9]*\) steps.*/\1/p' <<< "$line")
  h=${line##*state_hash }
  h=${h%% *}
  walls[$side,$name]+="$w "
  steps[$side,$name]=$s
  if [[ -n ${hash[$side,$name]:-} && ${hash[$side,$name]} != "$h" ]]; then
    echo "whole_run: $side $name: state hash $h differs from its earlier run's ${hash[$side,$name]}" >&2
  fi
  hash[$side,$name]=$h
  printf '%-6s %-6s %9s s  %9s steps  %s\n' "$name" "$side" "$w" "$s" "$h"
}

echo "whole_run: N = $n coarse, $m fine, 5 d box, one thread${cpu:+, CPU $cpu}; before $before, after $after"
for ((r = 0; r < repeats; ++r)); do
  for name in coarse fine; do
    if (( r % 2 == 0 )); then run before $name; run after $name
    else run after $name; run before $name; fi
  done
done

median() { tr ' ' '\n' <<< "$1" | sed '/^$/d' | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
echo
printf '%-6s %11s %11s %7s  %-16s %-16s %s\n' scene before_s after_s ratio hash_before hash_after same
for name in coarse fine; do
  b=$(median "${walls[before,$name]}") a=$(median "${walls[after,$name]}")
  ratio=$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.3f", a / b}')
  same=yes; [[ ${hash[before,$name]} == "${hash[after,$name]}" ]] || same=NO
  printf '%-6s %11s %11s %7s  %-16s %-16s %s\n' "$name" "$b" "$a" "$ratio" "${hash[before,$name]}" "${hash[after,$name]}" "$same"
done
