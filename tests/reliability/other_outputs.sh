#!/usr/bin/env bash
# A run writes only its own files: an existing name of its output that is not a regular file
# (FIFO, folder, symbolic link) is refused before the run and left as it was; so are the
# files of another output (a twin OUT / OUT.h5, OUT_box.h5 beside OUT.h5, a snapshot name
# another .pvd lists, another output being written); the lock is one per output stem; the
# snapshots of an earlier run with more of them are removed, and only those.
source "$(dirname "$0")/lib.sh"
# expect NAME TEXT COMMAND...: exit 2 within 10 s, TEXT in stderr, and no packing written.
expect_refused() {
  local name=$1 text=$2; shift 2
  local rc; rc=$(status_of timeout 10 "$@")
  why="exit $rc, expected 2: $(head -c 300 err)"; check "$name-exit-2" test "$rc" = 2
  why="'$text' not in: $(head -c 300 err)"; check "$name-names-cause" grep -qF -- "$text" err
}
snaps=(--set 'output.snapshot_times_s=[0.002, 0.004, 0.006, 0.008]')

# A FIFO (or folder, or link) at each name of the set: refused, and still what it was.
for name in f.h5 f.vtp f.pvd f_box.vtp f_0002.vtp f.h5.ckpt f.lock; do
  rm -rf f.* f_*; mkfifo "$name"
  expect_refused "fifo-$name" "$name exists and is a FIFO" "$packsim" run "$scene" -o f.h5 "${small[@]}" "${snaps[@]}"
  why="$(ls -l)"; check "fifo-$name-kept" test -p "$name"
  why="$(ls)"; check "fifo-$name-nothing-written" test ! -e f.h5 -o "$name" = f.h5
done
rm -rf f.* f_*; mkdir f.pvd
expect_refused "folder-pvd" "f.pvd exists and is a folder" "$packsim" run "$scene" -o f.h5 "${small[@]}"
rm -rf f.*; echo target > elsewhere.txt; ln -s elsewhere.txt f.vtp
expect_refused "symlink-vtp" "f.vtp exists and is a symbolic link" "$packsim" run "$scene" -o f.h5 "${small[@]}"
check "symlink-vtp-kept" test -L f.vtp
check "symlink-target-kept" grep -q target elsewhere.txt
rm -f f.*

# Twins: -o a after -o a.h5 (another seed), and the other way round.
"$packsim" run "$scene" -o a.h5 "${small[@]}" >/dev/null
sums=$(cat a.vtp a.pvd a_box.vtp | md5sum)
expect_refused "twin-a-after-a.h5" "a.h5 is another packing with the same ParaView files" \
  "$packsim" run "$scene" -o a "${small[@]}" --set run.seed=9
why="a.h5's ParaView files changed"; check "twin-a-after-a.h5-kept" test "$(cat a.vtp a.pvd a_box.vtp | md5sum)" = "$sums"
check "twin-a-not-written" test ! -e a
mkdir t && "$packsim" run "$scene" -o t/b "${small[@]}" >/dev/null
expect_refused "twin-b.h5-after-b" "t/b is another packing" "$packsim" run "$scene" -o t/b.h5 "${small[@]}"
# A folder beside the output with its stem's name is not a packing: no twin.
mkdir c; rc=$(status_of "$packsim" run "$scene" -o c.h5 "${small[@]}")
why="exit $rc: $(head -c 300 err)"; check "folder-of-the-stem-is-no-twin" test "$rc" = 0

# Another output's ParaView names.
expect_refused "box-of-another" "a_box.vtp, which this run would write, is the box outline of another output, a.h5" \
  "$packsim" run "$scene" -o a_box.h5 "${small[@]}"
why="a.h5's ParaView files changed"; check "box-of-another-kept" test "$(cat a.vtp a.pvd a_box.vtp | md5sum)" = "$sums"
"$packsim" run "$scene" -o s.h5 "${small[@]}" "${snaps[@]}" >/dev/null
expect_refused "snapshot-of-another" "s_0001.vtp, which this run would write, is the snapshot of another output" \
  "$packsim" run "$scene" -o s_0001.h5 "${small[@]}"
# And the other way: a.h5's run would write over a_box.h5's own a_box.vtp.
mkdir w && "$packsim" run "$scene" -o w/a_box.h5 "${small[@]}" >/dev/null
expect_refused "box-name-is-another-final-state" "w/a_box.vtp, which this run would write, is the final state" \
  "$packsim" run "$scene" -o w/a.h5 "${small[@]}"

# While a run writes: one lock per stem (-o b.h5 and -o b), and its names are claimed.
long=(--set particles.count=64 --set end.max_time_s=50 --set end.speed_tolerance=1e-300 --quiet)
"$packsim" run "$scene" -o r.h5 "${long[@]}" 2>first.err & first=$!
for _ in $(seq 200); do [[ -f r.lock ]] && break; sleep 0.05; done
expect_refused "same-stem-concurrent" "another packsim (PID $first)" "$packsim" run "$scene" -o r "${long[@]}"
expect_refused "other-stem-concurrent" "r_box.vtp, which this run would write, is the box outline of another output, r.lock" \
  "$packsim" run "$scene" -o r_box.h5 "${long[@]}"
kill -TERM $first; wait $first; rc=$?
why="first writer exit $rc, expected 4: $(tail -c 300 first.err)"; check "first-writer-unharmed" test "$rc" = 4

# A lock name held by a file that is no lock: refused, the file kept.
mkdir k && echo "my notes" > k/n.lock
expect_refused "foreign-lock-file" "k/n.lock exists and is not a packsim lock file" "$packsim" run "$scene" -o k/n.h5 "${small[@]}"
check "foreign-lock-file-kept" grep -q "my notes" k/n.lock

# Stale snapshots: 4 then 2 into the same -o; a file named like a snapshot that the earlier
# .pvd does not list is not ours and stays.
mkdir st && cd st
"$packsim" run "$scene" -o p.h5 "${small[@]}" "${snaps[@]}" >/dev/null
echo mine > p_0007.vtp
"$packsim" run "$scene" -o p.h5 "${small[@]}" --set 'output.snapshot_times_s=[0.002, 0.004]' >/dev/null
why="$(ls)"; check "stale-snapshots-removed" test ! -e p_0002.vtp -a ! -e p_0003.vtp
why="$(ls)"; check "new-snapshots-kept" test -s p_0000.vtp -a -s p_0001.vtp
check "unlisted-snapshot-name-kept" grep -q mine p_0007.vtp
why="$(cat p.pvd)"; check "pvd-lists-two-snapshots" test "$(grep -c '_000' p.pvd)" = 2
cd ..
check "no-temporaries" no_temporaries
finish
