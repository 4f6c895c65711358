#!/usr/bin/env bash
# Device nodes made in the scratch folder (mknod: root only; otherwise the test is skipped
# with status 77), never the system's: a null device given as -o, or at a ParaView name of
# the output, is refused and stays a device; a zero device (endless) as scene, packing,
# --from or behind a checkpoint link is refused within seconds; a full device as stdout
# makes the run fail.
source "$(dirname "$0")/lib.sh"
if [[ $(id -u) -ne 0 ]]; then echo "devices.sh: skipped (mknod needs root)"; exit 77; fi
expect() {  # NAME STATUS TEXT COMMAND...: exit STATUS within 5 s and TEXT in stderr
  local name=$1 want=$2 text=$3; shift 3
  local rc; rc=$(status_of timeout 5 "$@")
  why="exit $rc, expected $want: $(head -c 300 err)"; check "$name-exit-$want" test "$rc" = "$want"
  why="'$text' not in: $(head -c 300 err)"; check "$name-names-cause" grep -qF -- "$text" err
}
mknod fakenull c 1 3 && mknod fakezero c 1 5 && mknod fakefull c 1 7 || { echo "mknod failed"; exit 2; }

expect "null-as-output" 2 "fakenull exists and is a character device" "$packsim" run "$scene" -o fakenull "${small[@]}"
check "null-as-output-still-a-device" test -c fakenull
why="$(ls)"; check "null-as-output-nothing-beside" test ! -e fakenull.vtp -a ! -e fakenull.pvd -a ! -e fakenull_box.vtp -a ! -e fakenull.lock
for name in n.h5 n.vtp n.pvd n_box.vtp n.h5.ckpt n.lock; do
  mknod "$name" c 1 3
  expect "null-as-$name" 2 "$name exists and is a character device" "$packsim" run "$scene" -o n.h5 "${small[@]}"
  check "null-as-$name-still-a-device" test -c "$name"
  rm -f "$name"
done
why="$(ls)"; check "no-output-written" test ! -e n.h5 -a ! -e n.vtp

expect "zero-as-scene" 2 "is a character device, not a scene file" "$packsim" check fakezero
expect "zero-as-packing" 2 "is not a regular file" "$packstat" fakezero -o tables --quiet
expect "zero-as-from" 2 "is a character device" "$packsim" bench "$scene" --from fakezero --steps 1
ln -s fakezero z.h5.ckpt
expect "zero-behind-checkpoint-link" 2 "z.h5.ckpt exists and is a symbolic link" \
  "$packsim" run "$scene" -o z.h5 "${small[@]}" --resume
check "zero-still-a-device" test -c fakezero

expect "full-stdout-run" 1 "cannot write to the standard output" \
  bash -c '"$0" run "$1" -o full.h5 --set particles.count=64 --set end.max_time_s=0.01 --quiet >fakefull' "$packsim" "$scene"
expect "full-stdout-packstat" 1 "cannot write to the standard output" bash -c '"$0" full.h5 -o tables >fakefull' "$packstat"
finish
