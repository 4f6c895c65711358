#!/usr/bin/env bash
# packsim benchmark (bench/README.md): ns per particle-step for the 1000 µm scene without van der Waals
# and the 1 µm scene with it, N = 1024 and 8192, 1 and 2 threads, plus LIGGGHTS on the coarse
# scene in the same run and the wall-time ratios. Definitions: bench/README.md.
#
#   bench/run_bench.sh [--quick] [-b PACKSIM] [-o OUTDIR] [-p PACKING.h5] [-f FINE.h5] [-c CPU]
#
# --quick    a smoke test (< 3 min): N = 1024 only, fewer steps, partially settled states
#            (1000 µm: t = 0.2 s; 1 µm: t = 1 ms) instead of the settled beds, a 2e4-step
#            LIGGGHTS run (free fall only): not the target measurement.
# -b PACKSIM the binary (default: build/engine/packsim under the repository root, the build of
#            ./run.sh build, else build-engine/engine/packsim, engine/README.md's)
# -o OUTDIR  where packings and logs go (default results/bench/packsim, ignored by git)
# -p FILE    use this packing as the representative state instead of making one (skips the
#            whole settling run, so no settling ratio is printed)
# -f FILE    the 1 µm scene's own settled bed (N = 1024, d = 1 µm) for the "own bed" rows;
#            default OUTDIR/fine_1um.h5, made once by a settling run in the recommended 1 µm
#            settings (implicit dashpot, factor 0.05; 26 min on one thread here) and reused
#            (delete it to make it again, e.g. after a change to the scene)
# -c CPU     run every one-thread command (packsim and LIGGGHTS) on this CPU (taskset): on a
#            machine whose CPUs differ in speed (seen: one of two vCPUs 40 % slower, for hours)
#            the ratios then compare like with like. Two-thread runs stay unpinned.
# The table goes to stdout (and OUTDIR/table.md); the last line is key=value pairs.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
packsim="$repo/build/engine/packsim"
[[ -x $packsim ]] || packsim="$repo/build-engine/engine/packsim"
out="$repo/results/bench/packsim"
quick=0
packing=""
fine=""
pin=()
while (( $# )); do
  case $1 in
    --quick) quick=1 ;;
    -b) packsim=$2; shift ;;
    -o) out=$2; shift ;;
    -p) packing=$2; shift ;;
    -f) fine=$2; shift ;;
    -c) pin=(taskset -c "$2"); shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "run_bench.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -x $packsim ]] || { echo "run_bench.sh: $packsim not found (build it, or pass -b)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
scene="$repo/scenes/paper.yaml"
novdw=(--set forces.particle.van_der_waals=false --set forces.floor.van_der_waals=false)
log="$out/bench.log"
: > "$log"

# key=value from the last line of a packsim bench output
kv() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" <<< "$2" | tail -n 1; }

say() { echo "$*" >&2; echo "$*" >> "$log"; }

# the wall time (s) from the summary line of a packsim run
run_wall() { sed -n 's/.* \([0-9.]*\) s wall.*/\1/p' <<< "$1"; }

# ---- 1. the whole settling run (coarse, N = 1024, 1 thread) = the representative state --------
settle_wall="" settle_steps="" settle_ns=""
if [[ -z $packing ]]; then
  packing="$out/coarse_1024.h5"
  if (( quick )); then
    say "run_bench: partially settled coarse state (t = 0.2 s) -> $packing"
    line=$("${pin[@]}" "$packsim" run "$scene" "${novdw[@]}" --set end.max_time_s=0.2 --threads 1 --quiet -o "$packing")
  else
    say "run_bench: whole settling run, 1000 um, N = 1024, 1 thread -> $packing"
    line=$("${pin[@]}" "$packsim" run "$scene" "${novdw[@]}" --threads 1 --quiet -o "$packing")
    settle_wall=$(run_wall "$line")
    settle_steps=$(sed -n 's/.* after \([0-9]*\) steps.*/\1/p' <<< "$line")
    settle_ns=$(sed -n 's/.*(\([0-9.]*\) ns per particle-step).*/\1/p' <<< "$line")
  fi
  say "$line"
fi

# ---- 1b. the 1 µm scene's own settled bed --------------------------------------------------------
# The explicit scheme cannot settle it (~1e9 steps of 5.5e-12 s); the implicit dashpot in the
# recommended 1 µm settings (studies/table2_recommended.yaml) does, in ~1e7 steps. Not timed:
# only the state is used, timed below in the explicit scheme like every other entry.
fine_settings=(--set particles.diameter_m=1e-6 --set integrator.scheme=implicit_dashpot
               --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05)
if [[ -z $fine ]]; then
  if (( quick )); then
    fine="$out/fine_1um_partial.h5"
    say "run_bench: partially settled 1 um state (t = 1 ms, implicit dashpot, factor 0.2) -> $fine"
    line=$("$packsim" run "$scene" "${fine_settings[@]}" --set time_step.safety_factor=0.2 --set end.max_time_s=1e-3 \
             --threads 2 --quiet -o "$fine")
    say "$line"
  else
    fine="$out/fine_1um.h5"
    if [[ -f $fine ]]; then
      say "run_bench: the 1 um scene's settled bed: reusing $fine"
    else
      # An interrupted run left its checkpoint (packsim writes one every 5 min): go on from it.
      resume=(); [[ -f $fine.ckpt ]] && resume=(--resume)
      say "run_bench: the 1 um scene's settled bed (implicit dashpot, factor 0.05, 2 threads; not timed) -> $fine ${resume[*]}"
      # (Its progress lines go to stderr: the run takes a while.)
      line=$("$packsim" run "$scene" "${fine_settings[@]}" --threads 2 -o "$fine" "${resume[@]}")
      say "$line"
    fi
  fi
fi

# ---- 2. the table -------------------------------------------------------------------------------
# Steps per configuration: about 1e7 particle-steps coarse and on the 1 µm scene's own bed,
# 2e6 on the scaled bed (full); a fifth (quick).
if (( quick )); then sizes=(1024); coarse_ps=2000000; fine_ps=400000
else sizes=(1024 8192); coarse_ps=10000000; fine_ps=2000000; fi
# Entries: 1000 = the coarse scene on its settled bed; 1 = the 1 µm scene on that bed scaled
# to 1 µm (porosity 0.38: ~4x the far pairs of its own bed, the worst case); 1own = the 1 µm
# scene on its own settled bed (step 1b). far[...] = listed far pairs per particle.
declare -A ns far
for d in 1000 1 1own; do
  for n in "${sizes[@]}"; do
    for t in 1 2; do
      if [[ $d == 1000 ]]; then extra=("${novdw[@]}"); ps=$coarse_ps; from=$packing
      elif [[ $d == 1 ]]; then extra=(--set particles.diameter_m=1e-6); ps=$fine_ps; from=$packing
      else extra=(--set particles.diameter_m=1e-6); ps=$coarse_ps; from=$fine; fi  # (about the coarse cost: as many steps)
      steps=$(( ps / n ))
      one=(); (( t == 1 )) && one=("${pin[@]}")
      res=$("${one[@]}" "$packsim" bench "$scene" "${extra[@]}" --set particles.count=$n --threads $t \
              --from "$from" --tile $(( n / 1024 )) --steps $steps)
      say "$res"
      ns[$d,$n,$t]=$(kv bench_ns_per_particle_step "$res")
      far[$d,$n]=$(sed -n 's/.* \([0-9.]*\) far).*/\1/p' <<< "$res" | tail -n 1)
    done
  done
done

# The 1 µm scene with the far pairs' van der Waals held for K steps (a knob that changes the
# physics, priced in docs/workflow.md; not the paper's scene), 1 thread.
far_intervals=(4 16)
for k in "${far_intervals[@]}"; do
  for n in "${sizes[@]}"; do
    steps=$(( fine_ps / n ))
    res=$("${pin[@]}" "$packsim" bench "$scene" --set particles.diameter_m=1e-6 --set van_der_waals.far_update_interval_steps=$k \
            --set particles.count=$n --threads 1 --from "$packing" --tile $(( n / 1024 )) --steps $steps)
    say "$res"
    ns[far$k,$n,1]=$(kv bench_ns_per_particle_step "$res")
  done
done

# ---- 3. LIGGGHTS on the coarse scene, and packsim for the same steps and dt ------------------
if (( quick )); then lsteps=20000; lchunk=10000; else lsteps=400000; lchunk=50000; fi
rest_windows=12  # 0.61 s of simulated time: packsim's own run is at rest after 9 windows
say "run_bench: LIGGGHTS, $lsteps steps"
lres=$("${pin[@]}" "$here/liggghts/run_liggghts.sh" -o "$out/liggghts" -n $lsteps -c $lchunk 2>> "$log" | tail -n 1) || lres=""
say "$lres"
lg_loop=$(kv liggghts_loop_s "$lres"); lg_wall=$(kv liggghts_wall_s "$lres")
lg_ns=$(kv liggghts_ns_per_particle_step "$lres")
say "run_bench: packsim, the same $lsteps steps of dt = 7e-7 s from its initial column, 1 thread"
pres=$("${pin[@]}" "$packsim" bench "$scene" "${novdw[@]}" --set time_step.value_s=7e-7 --threads 1 --steps $lsteps)
say "$pres"
same_wall=$(kv bench_wall_s "$pres"); same_ns=$(kv bench_ns_per_particle_step "$pres")

# The same LIGGGHTS scene run in packsim's rest windows, packsim's rest criterion applied at
# the end of each (full mode only): its run to the same definition of "at rest".
# This machine's speed drifts by tens of per cent within minutes, so packsim's whole settling
# run is repeated right before and right after it and the ratio uses the mean of the two.
lg_rest_loop="" lg_rest_steps="" lg_rest_window="" settle_around=()
settle_again() {
  local line
  line=$("${pin[@]}" "$packsim" run "$scene" "${novdw[@]}" --threads 1 --quiet -o "$out/coarse_1024_again.h5")
  say "$line"
  settle_around+=("$(run_wall "$line")")
}
if (( ! quick )) && [[ -n $settle_wall ]]; then
  say "run_bench: packsim's whole settling run again, before the LIGGGHTS run to rest"
  settle_again
  say "run_bench: LIGGGHTS in packsim's rest windows, $rest_windows windows"
  rres=$("${pin[@]}" "$here/liggghts/run_liggghts.sh" -o "$out/liggghts_windows" -w $rest_windows 2>> "$log" | tail -n 1) || rres=""
  say "$rres"
  lg_rest_window=$(kv liggghts_rest_window "$rres")
  lg_rest_loop=$(kv liggghts_rest_loop_s "$rres"); lg_rest_steps=$(kv liggghts_rest_steps "$rres")
  say "run_bench: packsim's whole settling run again, after it"
  settle_again
fi
settle_mean=$( (( ${#settle_around[@]} == 2 )) && awk -v a="${settle_around[0]}" -v b="${settle_around[1]}" 'BEGIN { printf "%.3f", (a + b) / 2 }' || true)

# ---- report ---------------------------------------------------------------------------------------
bed_word=$( (( quick )) && echo "partially settled" || echo settled)
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "" || b == "" || b + 0 == 0) print "n/a"; else printf "%.3f", a / b }'; }
{
  echo "| scene | state | N | far pairs listed per particle | ns/particle-step, 1 thread | ns/particle-step, 2 threads |"
  echo "|---|---|---|---|---|---|"
  for d in 1000 1own 1; do
    for n in "${sizes[@]}"; do
      case $d in
        1000) label="1000 µm, no vdW | its $bed_word bed" ;;
        1own) label="1 µm, vdW | its own $bed_word bed" ;;
        1) label="1 µm, vdW | the 1000 µm bed scaled (worst case)" ;;
      esac
      echo "| $label | $n | ${far[$d,$n]} | ${ns[$d,$n,1]} | ${ns[$d,$n,2]} |"
    done
  done
  for k in "${far_intervals[@]}"; do
    for n in "${sizes[@]}"; do
      echo "| 1 µm, vdW, far pairs every $k steps (changes the physics) | the 1000 µm bed scaled | $n | | ${ns[far$k,$n,1]} | – |"
    done
  done
  echo
  for n in "${sizes[@]}"; do
    echo "1 µm / 1000 µm cost per particle-step, N = $n, each scene on its own $bed_word bed: 1 thread $(ratio "${ns[1own,$n,1]}" "${ns[1000,$n,1]}"), 2 threads $(ratio "${ns[1own,$n,2]}" "${ns[1000,$n,2]}") (target <= 2)"
    echo "  the 1 µm scene on the 1000 µm bed scaled (worst case): 1 thread $(ratio "${ns[1,$n,1]}" "${ns[1000,$n,1]}"), 2 threads $(ratio "${ns[1,$n,2]}" "${ns[1000,$n,2]}")"
    for k in "${far_intervals[@]}"; do
      echo "  the same with the far pairs every $k steps: 1 thread $(ratio "${ns[far$k,$n,1]}" "${ns[1000,$n,1]}")"
    done
  done
  echo
  echo "LIGGGHTS, $lsteps steps: loop ${lg_loop:-n/a} s, wall ${lg_wall:-n/a} s, ${lg_ns:-n/a} ns/particle-step"
  echo "packsim, the same $lsteps steps (dt 7e-7 s): ${same_wall} s, ${same_ns} ns/particle-step; ratio packsim/LIGGGHTS loop $(ratio "$same_wall" "$lg_loop")"
  if [[ -n $settle_wall ]]; then
    echo "packsim whole settling run: ${settle_steps} steps, ${settle_wall} s, ${settle_ns} ns/particle-step; ratio to the LIGGGHTS run $(ratio "$settle_wall" "$lg_loop") (target <= 0.333)"
    if [[ -n $lg_rest_loop ]]; then
      echo "LIGGGHTS to packsim's rest criterion: at rest after window ${lg_rest_window} (${lg_rest_steps} steps), loop ${lg_rest_loop} s; packsim's whole settling run right before and after it ${settle_around[*]} s; ratio of their mean to it $(ratio "$settle_mean" "$lg_rest_loop") (the same rule for both; target <= 0.333)"
    elif [[ -n $lg_rest_window ]]; then
      echo "LIGGGHTS to packsim's rest criterion: not at rest within $rest_windows windows (no ratio)"
    fi
  fi
  if (( quick )); then echo "(--quick: N = 1024 only, partially settled states, LIGGGHTS in free fall only)"; fi
} | tee "$out/table.md"
printf 'bench_quick=%d' "$quick"
for d in 1000 1 1own; do for n in "${sizes[@]}"; do for t in 1 2; do
  key=$([[ $d == 1own ]] && echo 1um_own || echo "${d}um")
  printf ' ns_%s_N%s_t%s=%s' "$key" "$n" "$t" "${ns[$d,$n,$t]}"; done; done; done
for n in "${sizes[@]}"; do
  printf ' ratio_1um_own_N%s_t1=%s ratio_1um_scaled_N%s_t1=%s' "$n" "$(ratio "${ns[1own,$n,1]}" "${ns[1000,$n,1]}")" \
    "$n" "$(ratio "${ns[1,$n,1]}" "${ns[1000,$n,1]}")"; done
for k in "${far_intervals[@]}"; do for n in "${sizes[@]}"; do
  printf ' ns_1um_far%s_N%s_t1=%s' "$k" "$n" "${ns[far$k,$n,1]}"; done; done
printf ' liggghts_loop_s=%s packsim_same_steps_s=%s ratio_same_steps=%s' "${lg_loop:-}" "$same_wall" "$(ratio "$same_wall" "$lg_loop")"
printf ' packsim_settle_s=%s packsim_settle_steps=%s ratio_settle=%s' "${settle_wall:-}" "${settle_steps:-}" "$(ratio "$settle_wall" "$lg_loop")"
printf ' liggghts_rest_steps=%s liggghts_rest_loop_s=%s ratio_settle_same_rule=%s\n' "${lg_rest_steps:-}" "${lg_rest_loop:-}" "$(ratio "$settle_mean" "$lg_rest_loop")"
