#!/usr/bin/env bash
# A full disk: a failed write leaves every earlier file as it was, no temporary file behind,
# exit 1 (not a crash), for the final output and for the checkpoint written on SIGTERM. Run
# with a file-size limit (ulimit -f), and on a small tmpfs where this user may mount one.
source "$(dirname "$0")/lib.sh"

"$packsim" run "$scene" -o a.h5 "${small[@]}" --set run.seed=1 >/dev/null || { echo "setup run failed"; exit 2; }
cp a.h5 a.h5.before && cp a.vtp a.vtp.before
h5=$(stat -c %s a.h5) vtp=$(stat -c %s a.vtp)
# ulimit -f counts 1024-byte blocks. Between the two sizes: the .vtp fits, the .h5 does not.
between=$(( (vtp + h5) / 2 / 1024 ))
for limit in $between 4; do
  rc=$(ulimit -f "$limit"; status_of "$packsim" run "$scene" -o a.h5 "${small[@]}" --set run.seed=2)
  why="exit $rc, expected 1: $(tail -c 300 err)"; check "output-limit-${limit}k-exit-1" test "$rc" = 1
  check "output-limit-${limit}k-message-names-file" grep -q 'a\.\(h5\|vtp\)' err
  why="a.h5 changed"; check "output-limit-${limit}k-h5-kept" cmp -s a.h5 a.h5.before
  why="a.vtp changed or gone"; check "output-limit-${limit}k-vtp-kept" cmp -s a.vtp a.vtp.before
  why="$(ls)"; check "output-limit-${limit}k-no-temporaries" no_temporaries
done

# SIGTERM when the checkpoint cannot be written: the previous checkpoint is kept, exit 1.
# Never at rest (end.speed_tolerance): it runs until stopped.
long=(--set particles.count=64 --set end.max_time_s=50 --set end.speed_tolerance=1e-300
      --set run.checkpoint_interval_wall_s=0.05 --quiet)
"$packsim" run "$scene" -o c.h5 "${long[@]}" & pid=$!
for _ in $(seq 200); do [[ -f c.h5.ckpt ]] && break; sleep 0.05; done
kill -9 $pid; wait $pid 2>/dev/null
cp c.h5.ckpt c.ckpt.before
( ulimit -f 4; exec "$packsim" run "$scene" -o c.h5 "${long[@]}" --resume ) 2>err & pid=$!
sleep 1.5; kill -TERM $pid; wait $pid; rc=$?
why="exit $rc, expected 1: $(tail -c 300 err)"; check "sigterm-checkpoint-limit-exit-1" test "$rc" = 1
why="checkpoint changed"; check "sigterm-checkpoint-kept" cmp -s c.h5.ckpt c.ckpt.before
why="$(ls)"; check "sigterm-checkpoint-no-temporaries" no_temporaries
# The kept checkpoint still resumes (exit 4: interrupted again, a new checkpoint written).
"$packsim" run "$scene" -o c.h5 "${long[@]}" --resume 2>err & pid=$!
sleep 1.5; kill -TERM $pid; wait $pid; rc=$?
why="exit $rc, expected 4: $(tail -c 300 err)"; check "sigterm-checkpoint-resumes" test "$rc" = 4
# A real full file system: a tmpfs of 64 KiB holds one output (h5 + vtp), not two.
mkdir -p disk
if mount -t tmpfs -o size=64k tmpfs disk 2>/dev/null; then
  trap 'umount "$work/disk" 2>/dev/null' EXIT
  "$packsim" run "$scene" -o disk/a.h5 "${small[@]}" --set run.seed=1 >/dev/null
  cp disk/a.h5 a.h5.tmpfs && cp disk/a.vtp a.vtp.tmpfs
  rc=$(status_of "$packsim" run "$scene" -o disk/a.h5 "${small[@]}" --set run.seed=2)
  why="exit $rc, expected 1: $(tail -c 300 err)"; check "tmpfs-full-exit-1" test "$rc" = 1
  check "tmpfs-full-says-no-space" grep -q 'No space left' err
  why="a.h5 changed"; check "tmpfs-full-h5-kept" cmp -s disk/a.h5 a.h5.tmpfs
  why="a.vtp changed or gone"; check "tmpfs-full-vtp-kept" cmp -s disk/a.vtp a.vtp.tmpfs
  why="$(ls disk)"; check "tmpfs-full-no-temporaries" bash -c "! ls disk | grep -q tmp"
  # SIGTERM with the file system full: the checkpoint written before it is kept.
  rm -f disk/*
  "$packsim" run "$scene" -o disk/c.h5 "${long[@]}" & pid=$!
  for _ in $(seq 200); do [[ -f disk/c.h5.ckpt ]] && break; sleep 0.05; done
  kill -9 $pid; wait $pid 2>/dev/null
  cp disk/c.h5.ckpt c.ckpt.tmpfs
  cat /dev/zero > disk/filler 2>/dev/null  # the rest of the file system
  "$packsim" run "$scene" -o disk/c.h5 "${long[@]}" --resume 2>err & pid=$!
  sleep 1.5; kill -TERM $pid; wait $pid; rc=$?
  why="exit $rc, expected 1: $(tail -c 300 err)"; check "tmpfs-full-sigterm-exit-1" test "$rc" = 1
  why="checkpoint changed"; check "tmpfs-full-sigterm-checkpoint-kept" cmp -s disk/c.h5.ckpt c.ckpt.tmpfs
  umount disk; trap - EXIT
else
  echo "note: cannot mount a tmpfs here; the full file system is tested through ulimit -f only"
fi
finish
