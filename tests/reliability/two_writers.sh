#!/usr/bin/env bash
# Two writers of one output: the second is refused (exit 2) naming the first one's PID while
# the first runs; what a writer killed with SIGKILL left behind (temporary files, ParaView
# files without their .h5) is removed by the next run.
source "$(dirname "$0")/lib.sh"
# Never at rest (end.speed_tolerance): it runs until stopped.
long=(--set particles.count=64 --set end.max_time_s=50 --set end.speed_tolerance=1e-300
      --set run.checkpoint_interval_wall_s=0.05 --quiet)

for mode in fresh resume; do
  # fresh: another seed (both would return 0, the last one winning); resume: the same run twice.
  if [[ $mode == fresh ]]; then one=() two=(--set run.seed=9); else one=(--resume) two=(--resume); fi
  "$packsim" run "$scene" -o o.h5 "${long[@]}" "${one[@]}" 2>first.err & first=$!
  for _ in $(seq 200); do [[ -f o.h5.ckpt ]] && break; sleep 0.05; done
  cp o.h5.ckpt o.ckpt.before
  # (timeout: a writer that is not refused would run for minutes)
  rc=$(status_of timeout 10 "$packsim" run "$scene" -o o.h5 "${long[@]}" "${two[@]}")
  why="exit $rc, expected 2: $(tail -c 300 err)"; check "second-writer-$mode-exit-2" test "$rc" = 2
  why="$(cat err)"; check "second-writer-$mode-names-pid" grep -q "PID $first" err
  kill -TERM $first; wait $first; rc=$?
  why="first writer exit $rc, expected 4: $(tail -c 300 first.err)"; check "first-writer-$mode-unharmed" test "$rc" = 4
done
# Two writers in a race for one checkpoint (an orphan and its rerun): every try leaves a
# checkpoint that resumes.
for k in 1 2 3; do
  "$packsim" run "$scene" -o o.h5 "${long[@]}" --resume 2>/dev/null & a=$!
  "$packsim" run "$scene" -o o.h5 "${long[@]}" --resume 2>/dev/null & b=$!
  sleep 0.7; kill -TERM $a $b 2>/dev/null; wait $a $b
  "$packsim" run "$scene" -o o.h5 "${long[@]}" --resume 2>err & c=$!
  sleep 0.7; kill -TERM $c; wait $c; rc=$?
  why="resume after the race: exit $rc: $(tail -c 300 err)"; check "race-$k-checkpoint-resumes" test "$rc" = 4
done

# SIGKILL leaves temporaries; a fake set of them (PIDs of dead writers) and an orphan .vtp.
rm -f o.*
"$packsim" run "$scene" -o o.h5 "${small[@]}" >/dev/null
rm o.h5  # the ParaView files are now without their .h5, as after a kill between the renames
# A snapshot the orphan o.pvd lists (as after a run with more snapshots): ours, removed; one
# it does not list is not known to be ours, and is kept.
echo junk > o_0007.vtp && echo mine > o_0008.vtp
sed -i 's|</Collection>|<DataSet timestep="0.5" part="0" file="o_0007.vtp"/>\n</Collection>|' o.pvd
temporaries=(o.h5.tmp-999999 o.vtp.tmp-999999 o.pvd.tmp-999999 o_0000.vtp.tmp-999999 o_box.vtp.tmp-999999
             o.h5.ckpt.tmp-999999 o.h5.ckpt.tmp)
for f in "${temporaries[@]}"; do echo junk > "$f"; done
echo keep > o.h5.tmp-notapid  # not a name packsim gives a temporary file: left alone
"$packsim" run "$scene" -o o.h5 "${long[@]}" 2>err & pid=$!
sleep 1
for f in "${temporaries[@]}" o.vtp o.pvd o_box.vtp o_0007.vtp; do
  why="$f still there: $(ls)"; check "leftover-$f-removed" test ! -e "$f"
done
check "not-ours-kept" test -e o.h5.tmp-notapid
check "unlisted-snapshot-name-kept" grep -q mine o_0008.vtp
kill -9 $pid; wait $pid 2>/dev/null
why="$(ls)"; check "lock-of-killed-writer-does-not-block" test "$(status_of "$packsim" run "$scene" -o o.h5 "${small[@]}")" = 0
finish
