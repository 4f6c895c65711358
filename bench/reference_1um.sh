#!/usr/bin/env bash
# The paper-faithful (explicit) 1 µm packing, the reference the stable scheme's 1 µm error is measured
# against, and its implicit counterpart on the same scene: resumable, one run per call.
#
#   bench/reference_1um.sh MODE SEED [OUTDIR]
#         MODE: explicit[-winW][-spdS] | implicit[-sfF][-farK][-cold][-pwd][-tolT][-winW][-spdS]
#   environment: D_UM (default 1), COUNT (default 369), BOX_D (default 6): another size's
#         reference, on a scene of COUNT spheres in a BOX_D d box (keep COUNT / BOX_D^2 at
#         the paper's 1024 / 100, e.g. D_UM=2 COUNT=207 BOX_D=4.5)
#
# implicit: the recommended 1 µm setting (below); options, each changing one key of it:
#   sfF   time-step safety factor F (e.g. implicit-sf0.05);
#   farK  far pairs' van der Waals re-evaluated every K >= 2 steps
#         (van_der_waals.far_update_interval_steps = K);
#   cold  the conjugate-gradient solve started from zero (integrator.dashpot_warm_start =
#         false): the solver before the warm start existed, bit for bit;
#   pwd   the contacts' velocity predicted with the dashpot impulses
#         (integrator.contact_velocity = predicted_with_dashpot);
#   tolT  the conjugate-gradient solve stopped at tolerance T (integrator.dashpot_tolerance
#         = T, default 1e-6), written without a minus sign, e.g. tol0.0001.
# Both modes:
#   winW  the at-rest window W sqrt(d/g) at the default's creep speed
#         (end.window_sqrt_d_over_g = W, end.displacement_tolerance_diameters = 2e-4 W):
#         table2_recommended's win1; the window only decides when a settled bed stops
#         (docs/measurements.md §3.2).
#   spdS  the at-rest speed tolerance S sqrt(g d) (end.speed_tolerance = S; default 1e-3):
#         an explicit 2 µm bed kept one vibration at 5.5 times 1e-3 while no particle moved
#         (docs/measurements.md §3).
# explicit: 2.5e-11 s at 1 µm (below), the scene's own explicit step at any other size.
# A packsim without a key MODE sets refuses it: pass PACKSIM=... .
#
# Why a script and not a study: an explicit 1 µm packing takes hours (the dashpot binds the
# step; 2.56e8 steps of 2.5e-11 s), so a run is stopped and resumed, and a checkpoint is
# refused by any other build of packsim (checkpoint.hpp: another commit of the engine's
# sources, or other build options). The workflow rebuilds build/ at every commit, so these
# runs use a pinned copy
# of the engine, $PACKSIM (default OUTDIR/bin/packsim, copied from build/engine/packsim on the
# first call), and `--resume`: kill one with a single SIGTERM (exit 4, checkpoint written; or
# lose at most run.checkpoint_interval_wall_s), call again with the same arguments, and it
# continues bit for bit.
#
# The scene: scenes/paper.yaml at d = 1 µm, N = 369 in a 6 d box (the paper's particles per
# unit floor area, 1024 / (10 d)^2, hence its column height and bed depth; 6 d is the
# narrowest box wider than twice the neighbour reach, 2.83 d at 1 µm). The explicit step is
# 2.5e-11 s: the paper's 1e-10 s and 5e-11 s are unstable in our 1 µm beds (engine/README.md,
# docs/measurements.md §2.1), 2.5e-11 s ran a settled bed cleanly. The implicit counterpart is
# the first recommended setting at 1 µm (implicit dashpot, conjugate gradients, factor 0.2);
# table2_recommended's today is implicit-sf0.4-pwd-win1. At another size (D_UM) the same
# scene is scaled: COUNT spheres in a BOX_D d box, and the scene's explicit step. Then packstat reads the packing with table2_recommended's analysis settings.
# Compare the two modes: bench/compare_reference_1um.py [OUTDIR].
set -euo pipefail

usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 2 && $# -le 3 ]] || usage
mode=$1 seed=$2
outdir=${3:-bench/results/reference_1um}  # ignored by git except its runs.csv
root=$(cd "$(dirname "$0")/.." && pwd)
[[ $seed =~ ^[0-9]+$ ]] || { echo "reference_1um.sh: SEED must be a positive integer, got '$seed'" >&2; exit 2; }
d_um=${D_UM:-1} count=${COUNT:-369} box_d=${BOX_D:-6}
[[ $d_um =~ ^[0-9]+$ && $d_um -ge 1 ]] || { echo "reference_1um.sh: D_UM must be a whole number of micrometres >= 1, got '$d_um'" >&2; exit 2; }
[[ $count =~ ^[0-9]+$ && $count -ge 2 ]] || { echo "reference_1um.sh: COUNT must be an integer >= 2, got '$count'" >&2; exit 2; }
[[ $box_d =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "reference_1um.sh: BOX_D must be a positive number of diameters, got '$box_d'" >&2; exit 2; }

window_set() {  # option winW of either mode
  local w=${1#win}
  [[ $w =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "reference_1um.sh: option winW of MODE needs a window W in sqrt(d/g), e.g. win1, got '$1'" >&2; exit 2; }
  mode_set+=(--set end.window_sqrt_d_over_g="$w"
             --set end.displacement_tolerance_diameters="$(awk -v w="$w" 'BEGIN { printf "%.6g", 2e-4 * w }')")
}

implicit_set() {  # the implicit setting, then MODE's options (implicit[-sfF][-farK][-cold])
  mode_set=(--set integrator.scheme=implicit_dashpot --set integrator.dashpot_solver=conjugate_gradient)
  local f=0.2 opt
  IFS=- read -ra opts <<<"${mode#implicit}"
  for opt in "${opts[@]}"; do
    case $opt in
      "") ;;
      sf*) f=${opt#sf}
           [[ $f =~ ^0?\.[0-9]+$ ]] || { echo "reference_1um.sh: option sfF of MODE needs a factor F in (0, 1), e.g. sf0.05, got '$opt'" >&2; exit 2; } ;;
      far*) local k=${opt#far}
            [[ $k =~ ^[0-9]+$ && $k -ge 2 ]] || { echo "reference_1um.sh: option farK of MODE needs an integer K >= 2, got '$opt'" >&2; exit 2; }
            mode_set+=(--set van_der_waals.far_update_interval_steps="$k") ;;
      cold) mode_set+=(--set integrator.dashpot_warm_start=false) ;;
      pwd) mode_set+=(--set integrator.contact_velocity=predicted_with_dashpot) ;;
      tol*) local t=${opt#tol}
            [[ $t =~ ^[0-9]*\.?[0-9]+$ ]] || { echo "reference_1um.sh: option tolT of MODE needs a tolerance T without a minus sign, e.g. tol0.0001, got '$opt'" >&2; exit 2; }
            mode_set+=(--set integrator.dashpot_tolerance="$t") ;;
      win*) window_set "$opt" ;;
      spd*) speed_set "$opt" ;;
      *) echo "reference_1um.sh: unknown option '$opt' in MODE '$mode' (sfF, farK, cold, pwd, tolT, winW, spdS)" >&2; exit 2 ;;
    esac
  done
  mode_set+=(--set time_step.safety_factor="$f")
}
speed_set() {  # option spdS of either mode
  local s=${1#spd}
  [[ $s =~ ^[0-9]*\.?[0-9]+([eE]-?[0-9]+)?$ ]] || { echo "reference_1um.sh: option spdS of MODE needs a speed tolerance S in sqrt(g d), e.g. spd0.01, got '$1'" >&2; exit 2; }
  mode_set+=(--set end.speed_tolerance="$s")
}

explicit_set() {  # the explicit scheme, then MODE's options (explicit[-winW][-spdS])
  mode_set=(--set integrator.scheme=explicit)
  [[ $d_um != 1 ]] || mode_set+=(--set time_step.value_s=2.5e-11)
  local opt
  IFS=- read -ra opts <<<"${mode#explicit}"
  for opt in "${opts[@]}"; do
    case $opt in
      "") ;;
      win*) window_set "$opt" ;;
      spd*) speed_set "$opt" ;;
      *) echo "reference_1um.sh: unknown option '$opt' in MODE '$mode' (winW, spdS)" >&2; exit 2 ;;
    esac
  done
}
case $mode in
  explicit|explicit-*) explicit_set ;;
  implicit|implicit-*) implicit_set ;;
  *) echo "reference_1um.sh: MODE must be explicit[-winW][-spdS] or implicit[-sfF][-farK][-cold][-pwd][-tolT][-winW][-spdS], got '$mode'" >&2; exit 2 ;;
esac

packsim=${PACKSIM:-$outdir/bin/packsim}
if [[ ! -x $packsim ]]; then
  mkdir -p "$(dirname "$packsim")"
  cp "$root/build/engine/packsim" "$packsim"
fi
packstat=${PACKSTAT:-$root/build/analysis/packstat}

# The trade-off study's layout, so that bench/compare_reference_1um.py compares the two modes
# with the study's own definitions (workflow/scripts/tradeofflib.py).
run_dir=$outdir/variant~$mode/d_um~$d_um/seed~$seed
mkdir -p "$run_dir"
out=$run_dir/packing.h5
if [[ ! -f $out ]]; then
  "$packsim" run "$root/scenes/paper.yaml" -o "$out" \
    --set particles.diameter_m="${d_um}e-6" --set particles.count="$count" --set box.width_diameters="$box_d" \
    --set run.seed="$seed" "${mode_set[@]}" --resume 2>>"$run_dir/packsim.log"
fi
rm -rf "$run_dir/analysis"
"$packstat" "$out" -o "$run_dir/analysis" --sample slab --floor-margin-d 2 --surface-margin-d 2 \
  --contact-separation 1.005 >"$run_dir/packstat.log" 2>&1
echo "reference_1um.sh: $mode seed $seed done: $run_dir/analysis/"
