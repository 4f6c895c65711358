#!/usr/bin/env bash
# Cost per particle-step against N: `packsim bench --from` a settled bed tiled to
# N = 1024, 4096, 16384 and 65536 (--tile 1, 4, 16, 64: copies stacked in z in the same
# 10 d box), one thread, at 1000 µm (explicit, van der Waals off) and at 5 µm (implicit
# dashpot, conjugate gradients, factor 0.2, van der Waals on). Prints per entry the ns per
# particle-step (wall, and processor time: on a loaded machine the wall time also counts the
# waits), both ratios to N = 1024, the steps taken as one pass (the step wave, Simulation::step),
# the peak resident memory (/usr/bin/time) per particle and the marginal memory per particle
# added beyond N = 1024; the last line is key=value pairs.
#
#   bench/n_scaling.sh [-b PACKSIM] [-c CPU] [-o OUTDIR] [-p BED.h5] [-f FINE_BED.h5] [-s PS] [-n "N ..."]
#
# -b: packsim (default build/engine/packsim). -c CPU: taskset -c CPU for every timed run (pin
# compared timings, bench/README.md). -o: where the beds are kept (default results/bench/n_scaling).
# -p: a settled 1000 µm bed of N = 1024 (default OUTDIR/coarse_1024.h5, made once by a whole
# settling run of scenes/paper.yaml without van der Waals, about 30 s). -f: the fine entries'
# bed (default: the coarse bed, scaled to 5 µm by bench --from: a bed at the coarse porosity,
# denser than a settled 5 µm bed, so more pairs a particle: the fine laws at their most
# expensive). -s: particle-steps per entry (default 2e7; steps = PS / N). -n: the sizes.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
packsim=$repo/build/engine/packsim cpu="" out=$repo/results/bench/n_scaling bed="" fine_bed="" ps=20000000
sizes=(1024 4096 16384 65536)
usage() { echo "usage: $0 [-b PACKSIM] [-c CPU] [-o OUTDIR] [-p BED.h5] [-f FINE_BED.h5] [-s PS] [-n \"N ...\"]" >&2; exit 2; }
while getopts "b:c:o:p:f:s:n:" opt; do
  case $opt in
    b) packsim=$OPTARG ;;
    c) cpu=$OPTARG ;;
    o) out=$OPTARG ;;
    p) bed=$OPTARG ;;
    f) fine_bed=$OPTARG ;;
    s) ps=$(awk -v s="$OPTARG" 'BEGIN {printf "%d", s}') ;;
    n) read -r -a sizes <<< "$OPTARG" ;;
    *) usage ;;
  esac
done
(( OPTIND > $# )) || usage
[[ -x $packsim ]] || { echo "n_scaling: not an executable: $packsim" >&2; exit 2; }
for n in "${sizes[@]}"; do
  (( n % 1024 == 0 )) || { echo "n_scaling: -n: $n is not a multiple of the bed's 1024 particles" >&2; exit 2; }
done
mkdir -p "$out"
scene=$repo/scenes/paper.yaml
pin=(); [[ -n $cpu ]] && pin=(taskset -c "$cpu")
novdw=(--set forces.particle.van_der_waals=false --set forces.floor.van_der_waals=false)
fine=(--set particles.diameter_m=5e-6 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2)

if [[ -z $bed ]]; then
  bed=$out/coarse_1024.h5
  if [[ -f $bed ]]; then
    echo "n_scaling: reusing the settled bed $bed" >&2
  else
    echo "n_scaling: settling the 1000 um bed (N = 1024, no van der Waals) -> $bed" >&2
    "$packsim" run "$scene" "${novdw[@]}" --threads 1 --quiet -o "$bed" >&2
  fi
fi
[[ -n $fine_bed ]] || fine_bed=$bed

kv() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" <<< "$2" | tail -n 1; }
declare -A ns cpu rss
summary=()
printf '%-6s %7s %10s %8s %10s %9s %7s %10s %12s %12s\n' scene N ns/p-step ratio cpu_ns cpu_ratio waves rss_MiB \
  bytes/part marginal_B
for name in coarse fine; do
  if [[ $name == coarse ]]; then extra=("${novdw[@]}"); from=$bed; else extra=("${fine[@]}"); from=$fine_bed; fi
  for n in "${sizes[@]}"; do
    steps=$(( ps / n )); (( steps >= 100 )) || steps=100
    log=$(mktemp)
    line=$(/usr/bin/time -v -o "$log" "${pin[@]}" "$packsim" bench "$scene" "${extra[@]}" --set particles.count="$n" \
             --threads 1 --from "$from" --tile $(( n / 1024 )) --steps "$steps")
    kib=$(sed -n 's/.*Maximum resident set size (kbytes): \([0-9]*\).*/\1/p' "$log")
    rm -f "$log"
    ns[$name,$n]=$(kv bench_ns_per_particle_step "$line")
    cpu[$name,$n]=$(kv bench_cpu_ns_per_particle_step "$line")  # (a packsim before these keys: -)
    [[ -n ${cpu[$name,$n]} ]] || cpu[$name,$n]=-
    waves=$(kv bench_wave_steps "$line"); waves=${waves:--}/$steps
    rss[$name,$n]=$kib
    n0=${sizes[0]}
    ratio=$(awk -v a="${ns[$name,$n]}" -v b="${ns[$name,$n0]}" 'BEGIN {printf "%.3f", a / b}')
    cpu_ratio=-
    [[ ${cpu[$name,$n]} == - || ${cpu[$name,$n0]} == - ]] ||
      cpu_ratio=$(awk -v a="${cpu[$name,$n]}" -v b="${cpu[$name,$n0]}" 'BEGIN {printf "%.3f", a / b}')
    per=$(awk -v k="$kib" -v n="$n" 'BEGIN {printf "%.0f", k * 1024 / n}')
    marginal=-
    (( n > n0 )) && marginal=$(awk -v k="$kib" -v k0="${rss[$name,$n0]}" -v n="$n" -v n0="$n0" \
                                 'BEGIN {printf "%.0f", (k - k0) * 1024 / (n - n0)}')
    printf '%-6s %7d %10s %8s %10s %9s %7s %10.1f %12s %12s\n' "$name" "$n" "${ns[$name,$n]}" "$ratio" \
      "${cpu[$name,$n]}" "$cpu_ratio" "$waves" "$(awk -v k="$kib" 'BEGIN {print k / 1024}')" "$per" "$marginal"
    summary+=("ns_${name}_N$n=${ns[$name,$n]}" "ratio_${name}_N$n=$ratio" "cpu_ns_${name}_N$n=${cpu[$name,$n]}"
              "cpu_ratio_${name}_N$n=$cpu_ratio" "rss_bytes_per_particle_${name}_N$n=$per")
  done
done
echo "${summary[*]}"
