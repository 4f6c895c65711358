#!/usr/bin/env bash
# packstat's output folder never is, or holds, its input, and packstat deletes only what it
# wrote; a damaged packing file (byte flips) is refused with exit 2.
source "$(dirname "$0")/lib.sh"
mkdir run1
"$packsim" run "$scene" -o run1/packing.h5 --set particles.count=512 --set end.max_time_s=0.05 --quiet >/dev/null ||
  { echo "setup run failed"; exit 2; }
cp run1/packing.h5 packing.before

# Each case from the same state (a packstat that deletes its input would spoil the next).
restore() { rm -rf run1 && mkdir run1 && cp packing.before run1/packing.h5; }
for out in run1/packing.h5 run1 run1/ . "$work"; do
  restore
  rc=$(status_of "$packstat" run1/packing.h5 -o "$out" --quiet)
  why="exit $rc, expected 2: $(cat err)"; check "output-${out//\//_}-refused" test "$rc" = 2
  why="the input is gone or changed"; check "output-${out//\//_}-input-kept" cmp -s run1/packing.h5 packing.before
done
restore
mkdir mine && echo "my notes" > mine/notes.txt
rc=$(status_of "$packstat" run1/packing.h5 -o mine --quiet)
why="exit $rc: $(cat err)"; check "folder-with-foreign-file-refused" test "$rc" = 2
check "folder-with-foreign-file-kept" grep -q "my notes" mine/notes.txt
echo "a file" > plain
rc=$(status_of "$packstat" run1/packing.h5 -o plain --quiet)
why="exit $rc: $(cat err)"; check "existing-file-refused" test "$rc" = 2
check "existing-file-kept" grep -q "a file" plain
restore
# packstat's own earlier tables are replaced (the only folder it replaces).
"$packstat" run1/packing.h5 -o tables --quiet; rc=$?
rc2=$(status_of "$packstat" run1/packing.h5 -o tables --quiet)
why="exit $rc then $rc2: $(cat err)"; check "own-tables-replaced" test "$rc$rc2" = 00
check "own-tables-complete" test -s tables/summary.csv

# Byte flips anywhere in a packing file: each is refused naming the damage.
size=$(stat -c %s packing.before)
RANDOM=26
for k in $(seq 1 24); do
  pos=$(( (RANDOM * 32768 + RANDOM) % size ))
  cp packing.before flipped.h5
  byte=$(od -An -tu1 -j "$pos" -N1 flipped.h5 | tr -d ' ')
  printf "$(printf '\\%03o' $(( byte ^ (1 << (k % 8)) )))" | dd of=flipped.h5 bs=1 seek="$pos" conv=notrunc status=none
  rc=$(status_of timeout 60 "$packstat" flipped.h5 -o flipped_out --quiet)
  why="byte $pos: exit $rc: $(head -c 300 err)"; check "flip-$k-refused" test "$rc" = 2
  check "flip-$k-says-damaged" grep -q "damaged file" err
done
finish
