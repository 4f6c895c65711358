#!/usr/bin/env bash
# packsim's options and scene checked before the run, and the messages that name the real
# cause: -o naming a folder or the scene, several YAML documents, a null section, a rest
# window too short to mean anything, the normal force switched off, a given step above a
# stability limit.
source "$(dirname "$0")/lib.sh"
cp "$scene" scene.yaml && cp scene.yaml scene.before
expect() {  # NAME STATUS TEXT COMMAND...: exit STATUS within 20 s and TEXT in stderr
  local name=$1 want=$2 text=$3; shift 3
  cp scene.before scene.yaml  # each case from the scene itself (an old build overwrote it)
  local t0=$SECONDS rc; rc=$(status_of timeout 20 "$@")
  why="exit $rc, expected $want: $(head -c 300 err)"; check "$name-exit-$want" test "$rc" = "$want"
  why="'$text' not in: $(head -c 300 err)"; check "$name-names-cause" grep -qF -- "$text" err
}
mkdir existing
expect "output-existing-folder" 2 "existing folder" "$packsim" run scene.yaml -o existing "${small[@]}"
expect "output-trailing-slash" 2 "names a folder" "$packsim" run scene.yaml -o newdir/ "${small[@]}"
expect "output-is-the-scene" 2 "overwrite its scene file" "$packsim" run scene.yaml -o scene.yaml "${small[@]}"
check "output-is-the-scene-scene-kept" cmp -s scene.yaml scene.before
cp scene.yaml x.vtp
expect "vtp-is-the-scene" 2 "overwrite its scene file" "$packsim" run x.vtp -o x.h5 "${small[@]}"
check "vtp-is-the-scene-scene-kept" cmp -s x.vtp scene.before
cp scene.before x_0003.vtp  # a snapshot's name: the scene has snapshot times
expect "snapshot-vtp-is-the-scene" 2 "overwrite its scene file" "$packsim" run x_0003.vtp -o x.h5 "${small[@]}"
check "snapshot-vtp-is-the-scene-scene-kept" cmp -s x_0003.vtp scene.before

{ cat scene.before; printf -- '---\nparticles: {count: 5}\n'; } > two_docs.yaml
expect "two-yaml-documents" 2 "2 YAML documents" "$packsim" check two_docs.yaml
printf 'particles: ~\n' > null_section.yaml
expect "null-section" 2 "particles: expected a mapping" "$packsim" check null_section.yaml
printf 'material: 5\n' > scalar_section.yaml
expect "scalar-section" 2 "material: expected a mapping" "$packsim" check scalar_section.yaml
expect "window-1e-300" 2 "end.window_s" "$packsim" check scene.yaml --set end.window_s=1e-300

expect "normal-force-off" 3 "forces.particle.normal is false" \
  "$packsim" run scene.yaml -o off.h5 --set particles.count=64 --set forces.particle.normal=false --quiet
check "normal-force-off-no-wrong-remedy" bash -c "! grep -q 'time step is too large' err"

# More snapshot times than the output can hold: refused by check and at the start of run
# (it failed after the work, writing the packing; a SIGTERM's checkpoint was lost).
times=$(/usr/bin/python3 -c "print('[' + ', '.join(str(1e-6 * (k + 1)) for k in range(9000)) + ']')")
expect "9000-snapshots-check" 2 "output.snapshot_times_s: 9000 snapshot times, more than the output can hold" \
  "$packsim" check scene.yaml --set "output.snapshot_times_s=$times"
t0=$SECONDS
expect "9000-snapshots-run" 2 "output.snapshot_times_s: 9000 snapshot times" \
  "$packsim" run scene.yaml -o many.h5 --set particles.count=64 --set "output.snapshot_times_s=$times" --quiet
why="$((SECONDS - t0)) s"; check "9000-snapshots-refused-at-start" test $((SECONDS - t0)) -le 5
check "9000-snapshots-nothing-written" test ! -e many.h5 -a ! -e many.vtp -a ! -e many.lock

# A given step twice a printed limit: warned, naming the limit; half of it: no warning.
cp scene.before scene.yaml
explicit=(--set integrator.scheme=explicit)
dashpot=$("$packsim" check scene.yaml "${explicit[@]}" | sed -n 's/^dashpot_s: //p')
well=$("$packsim" check scene.yaml "${explicit[@]}" | sed -n 's/^vdw_well_s: //p')
for name in dashpot well; do
  value=${!name}
  twice=$(python3 -c "print(2 * $value)") half=$(python3 -c "print(0.5 * $value)")
  "$packsim" check scene.yaml "${explicit[@]}" --set time_step.value_s="$twice" >/dev/null 2>err
  why="no warning for value_s = 2 x $name limit $value: $(cat err)"
  check "step-twice-the-$name-limit-warned" grep -q "warning: time_step.value_s = .*${name/well/vdw_well}_s" err
  "$packsim" check scene.yaml "${explicit[@]}" --set time_step.value_s="$half" >/dev/null 2>err
  why="warned at half the $name limit: $(cat err)"
  check "step-half-the-$name-limit-silent" bash -c "! grep -q '${name/well/vdw_well}_s' err"
done
finish
