#!/usr/bin/env bash
# The paper-faithful (explicit) 1 µm packing, the reference issue 5's 1 µm target is measured
# against, and its implicit counterpart on the same scene: resumable, one run per call.
#
#   bench/reference_1um.sh MODE SEED [OUTDIR]
#         MODE: explicit | implicit[-sfF][-farK][-cold][-pwd]
#
# implicit: table2_recommended's setting (below); options, each changing one key of it:
#   sfF   time-step safety factor F (e.g. implicit-sf0.05);
#   farK  far pairs' van der Waals re-evaluated every K >= 2 steps
#         (van_der_waals.far_update_interval_steps = K);
#   cold  the conjugate-gradient solve started from zero (integrator.dashpot_warm_start =
#         false): the solver before the warm start existed, bit for bit;
#   pwd   the contacts' velocity predicted with the dashpot impulses
#         (integrator.contact_velocity = predicted_with_dashpot).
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
# issue 5's notes), 2.5e-11 s ran a settled bed cleanly. The implicit counterpart is
# table2_recommended's setting at 1 µm (implicit dashpot, conjugate gradients, factor 0.2).
# Then packstat reads the packing with table2_recommended's analysis settings.
# Compare the two modes: bench/compare_reference_1um.py [OUTDIR].
set -euo pipefail

usage() { sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 2 && $# -le 3 ]] || usage
mode=$1 seed=$2
outdir=${3:-/work/ref1um}
root=$(cd "$(dirname "$0")/.." && pwd)
[[ $seed =~ ^[0-9]+$ ]] || { echo "reference_1um.sh: SEED must be a positive integer, got '$seed'" >&2; exit 2; }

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
      *) echo "reference_1um.sh: unknown option '$opt' in MODE '$mode' (sfF, farK, cold, pwd)" >&2; exit 2 ;;
    esac
  done
  mode_set+=(--set time_step.safety_factor="$f")
}
case $mode in
  explicit) mode_set=(--set integrator.scheme=explicit --set time_step.value_s=2.5e-11) ;;
  implicit|implicit-*) implicit_set ;;
  *) echo "reference_1um.sh: MODE must be explicit or implicit[-sfF][-farK][-cold][-pwd], got '$mode'" >&2; exit 2 ;;
esac

packsim=${PACKSIM:-$outdir/bin/packsim}
if [[ ! -x $packsim ]]; then
  mkdir -p "$(dirname "$packsim")"
  cp "$root/build/engine/packsim" "$packsim"
fi
packstat=${PACKSTAT:-$root/build/analysis/packstat}

# The trade-off study's layout, so that bench/compare_reference_1um.py compares the two modes
# with the study's own definitions (workflow/scripts/tradeofflib.py).
run_dir=$outdir/variant~$mode/d_um~1/seed~$seed
mkdir -p "$run_dir"
out=$run_dir/packing.h5
if [[ ! -f $out ]]; then
  "$packsim" run "$root/scenes/paper.yaml" -o "$out" \
    --set particles.diameter_m=1e-6 --set particles.count=369 --set box.width_diameters=6 \
    --set run.seed="$seed" "${mode_set[@]}" --resume 2>>"$run_dir/packsim.log"
fi
rm -rf "$run_dir/analysis"
"$packstat" "$out" -o "$run_dir/analysis" --sample slab --floor-margin-d 2 --surface-margin-d 2 \
  --contact-separation 1.005 >"$run_dir/packstat.log" 2>&1
echo "reference_1um.sh: $mode seed $seed done: $run_dir/analysis/"
