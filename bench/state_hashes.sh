#!/usr/bin/env bash
# The final state hash of a fixed set of short runs, one for each composition of the force
# laws the pair kernel instantiates (explicit and implicit dashpot, both solvers, tension
# clipped, each normal, tangential law and friction load, van der Waals near and far, the
# floor, two threads). A refactoring of the laws or the kernel that changes no bit prints the same lines;
# compare two builds with `diff <(bench/state_hashes.sh A) <(bench/state_hashes.sh B)`.
#
#   bench/state_hashes.sh [PACKSIM]     (default build/engine/packsim; about two minutes on one core)
set -euo pipefail
packsim=${1:-build/engine/packsim}
scene=$(dirname "$0")/../scenes/paper.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
small=(--set particles.count=256 --set box.width_diameters=5 --quiet)
run() {  # NAME, then --set arguments
  local name=$1; shift
  local line
  line=$("$packsim" run "$scene" -o "$work/$name.h5" "${small[@]}" "$@")
  echo "$name ${line##*state_hash }"
}
run explicit_100um --set particles.diameter_m=1e-4 --set end.max_time_s=0.02
run explicit_1000um --set particles.diameter_m=1e-3 --set end.max_time_s=0.05
run explicit_10um_vdw --set particles.diameter_m=1e-5 --set end.max_time_s=0.004
run implicit_gs_20um --set particles.diameter_m=2e-5 --set end.max_time_s=0.01 \
  --set integrator.scheme=implicit_dashpot --set time_step.safety_factor=0.2
run implicit_cg_2um --set particles.diameter_m=2e-6 --set end.max_time_s=0.002 \
  --set integrator.scheme=implicit_dashpot --set integrator.dashpot_solver=conjugate_gradient \
  --set time_step.safety_factor=0.2
run implicit_clip_1um --set particles.diameter_m=1e-6 --set end.max_time_s=0.0003 --set box.width_diameters=6 \
  --set integrator.scheme=implicit_dashpot --set forces.dashpot_tension=clip --set time_step.safety_factor=0.2
run clip_100um --set particles.diameter_m=1e-4 --set end.max_time_s=0.02 --set forces.dashpot_tension=clip
run linear_spring_100um --set particles.diameter_m=1e-4 --set end.max_time_s=0.02 \
  --set forces.tangential_law=linear_spring
run load_net_20um --set particles.diameter_m=2e-5 --set end.max_time_s=0.005 --set forces.friction_load=net
run load_elastic_vdw_20um --set particles.diameter_m=2e-5 --set end.max_time_s=0.005 \
  --set forces.friction_load=elastic_plus_vdw
run load_elastic_100um --set particles.diameter_m=1e-4 --set end.max_time_s=0.02 --set forces.friction_load=elastic
# (OMP_WAIT_POLICY=passive: beside other work two spinning threads on two cores crawl.)
OMP_WAIT_POLICY=passive run threads2_10um --set particles.diameter_m=1e-5 --set end.max_time_s=0.001 --threads 2
run linear_normal_1000um --set particles.diameter_m=1e-3 --set end.max_time_s=0.05 --set forces.normal_law=linear \
  --set forces.linear_normal.stiffness_n_m=1e4 --set forces.linear_normal.damping_n_s_m=0.005
run dmt_100um --set particles.diameter_m=1e-4 --set end.max_time_s=0.02 --set forces.normal_law=dmt \
  --set forces.particle.van_der_waals=false --set forces.floor.van_der_waals=false
