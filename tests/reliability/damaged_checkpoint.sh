#!/usr/bin/env bash
# Byte flips anywhere in a checkpoint: each resume is refused with exit 2 naming the damage
# (the library-level test, tests/engine/test_reliability.cpp, also names the dataset).
source "$(dirname "$0")/lib.sh"
# Never at rest (end.speed_tolerance): it runs until stopped.
long=(--set particles.count=64 --set end.max_time_s=50 --set end.speed_tolerance=1e-300 --quiet)
"$packsim" run "$scene" -o c.h5 "${long[@]}" 2>/dev/null & pid=$!
sleep 1; kill -TERM $pid; wait $pid
[[ -f c.h5.ckpt ]] || { echo "setup: no checkpoint"; exit 2; }
cp c.h5.ckpt valid.ckpt
size=$(stat -c %s valid.ckpt)
RANDOM=62
for k in $(seq 1 30); do
  pos=$(( (RANDOM * 32768 + RANDOM) % size ))
  cp valid.ckpt c.h5.ckpt
  byte=$(od -An -tu1 -j "$pos" -N1 c.h5.ckpt | tr -d ' ')
  printf "$(printf '\\%03o' $(( byte ^ (1 << (k % 8)) )))" | dd of=c.h5.ckpt bs=1 seek="$pos" conv=notrunc status=none
  # (timeout: a resumed run that is not refused runs until stopped)
  rc=$(status_of timeout 5 "$packsim" run "$scene" -o c.h5 "${long[@]}" --resume)
  why="byte $pos: exit $rc: $(head -c 300 err)"; check "flip-$k-refused" test "$rc" = 2
  check "flip-$k-says-damaged" grep -q "damaged checkpoint" err
done
finish
