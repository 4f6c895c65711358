#!/usr/bin/env bash
# Builds the fuzz targets (clang, libFuzzer + ASan + UBSan) and runs each for a bounded time.
#   fuzz/run.sh [SECONDS_PER_TARGET] [TARGET...]     default 60 s, every target
#   fuzz/run.sh --build-only
# Exit status: 0 nothing found; 1 a target crashed, hung, leaked or broke its contract (the
# reproducer is copied to build-fuzz/findings/ and its path printed); 2 the build failed.
# The committed corpus (fuzz/corpus/<target>/) is only read: new coverage goes to a scratch
# copy under build-fuzz/, so a CI run leaves the tree clean. Set FUZZ_JOBS=N to fork N workers.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=60
build_only=0
if [[ ${1:-} == --build-only ]]; then build_only=1; shift; fi
if [[ ${1:-} =~ ^[0-9]+$ ]]; then seconds=$1; shift; fi
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(fuzz_packing_reader fuzz_scene_parser fuzz_checkpoint_reader)
# fuzz_checkpoint_reader needs the engine, which compiles with GCC only: it is the main build's
# random driver (build/tests/fuzz/fuzz_checkpoint_reader, FUZZ_MAIN_BUILD_DIR to change),
# run for the same time below; the others are libFuzzer targets.
checkpoint_driver=${FUZZ_MAIN_BUILD_DIR:-$root/build}/tests/fuzz/fuzz_checkpoint_reader
libfuzzer_targets=()
run_checkpoint=0
for t in "${targets[@]}"; do
  if [[ $t == fuzz_checkpoint_reader ]]; then run_checkpoint=1; else libfuzzer_targets+=("$t"); fi
done
targets=("${libfuzzer_targets[@]}")

if [[ ! -f $build/build.ninja ]]; then
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_C_COMPILER="${CC:-clang}" \
    -DCMAKE_CXX_COMPILER="${CXX:-clang++}" >/dev/null || exit 2
fi
ninja -C "$build" ${FUZZ_NINJA_JOBS:+-j "$FUZZ_NINJA_JOBS"} >/dev/null || { ninja -C "$build"; exit 2; }
[[ $build_only -eq 1 ]] && exit 0

# Leaks are findings. allocator_may_return_null=1: a huge malloc fails as glibc's would (libhdf5
# asks for whatever size a corrupt header claims and handles the NULL; ASan's default would
# abort inside it); operator new still throws std::bad_alloc, which the targets report.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1:allocator_may_return_null=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$here/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Which code a reproducer faults in: the first stack frame that is not the sanitizer or fuzzer
# runtime, libc or libstdc++. "libhdf5"/"yaml-cpp": a bug of that (uninstrumented) library,
# reported but not failing the run (fuzz/README.md, "Known upstream faults"); "ours": fails it.
# "not-reproducible": passes alone (e.g. a job's RSS grown by libhdf5's leaks): reported only.
# A timeout's report has no stack when the alarm lands in uninstrumented code ("<empty stack>":
# libhdf5 has no frame pointers), so a hang is triaged from a second replay (below).
first_frame() {  # reads a sanitizer report on stdin; the rule: fuzz/first_frame.awk
  awk -f "$here/first_frame.awk"
}
triage() {  # target artifact
  local out
  out=$(ASAN_OPTIONS=$ASAN_OPTIONS:fast_unwind_on_malloc=0 timeout 120 "$build/$1" -timeout=10 \
    -rss_limit_mb=2048 "$2" 2>&1) && { echo "not-reproducible"; return; }
  if grep -q 'libFuzzer: timeout' <<<"$out"; then
    # Replayed without the time limit and stopped mid-hang by SIGABRT: ASan's handler prints
    # the stack with the slow (DWARF) unwinder, which walks libhdf5's frames (no ptrace needed).
    out=$(ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0:handle_abort=1:fast_unwind_on_fatal=0 \
      timeout -s ABRT 8 "$build/$1" -timeout=0 -rss_limit_mb=2048 "$2" 2>&1)
  fi
  first_frame <<<"$out"
}

status=0
mkdir -p "$build/findings"
for t in "${targets[@]}"; do
  seeds=$here/corpus/$t
  work=$build/corpus/$t
  mkdir -p "$work" "$build/findings/$t"
  rm -f "$build/findings/$t"/*
  log=$build/$t.log
  echo "== $t: ${seconds} s from $(ls "$seeds" | wc -l) seeds"
  # Fork mode with -ignore_*: a fault does not end the run, so one libhdf5 bug cannot hide the
  # rest; each reproducer is triaged afterwards. -timeout: an input that takes 10 s is a hang;
  # -rss_limit_mb (also the malloc limit): a reader that allocates what a hostile header claims
  # is a finding, not a swap storm.
  nice "$build/$t" "$work" "$seeds" -fork="${FUZZ_JOBS:-1}" -ignore_crashes=1 \
    -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$build/findings/$t/" >"$log" 2>&1
  rc=$?
  grep -E '^#[0-9]+: cov' "$log" | tail -1
  # In fork mode libFuzzer exits non-zero when a job faulted even if ignored: the triage
  # below decides. Without any reproducer, a non-zero exit is a failure of its own.
  if [[ $rc -ne 0 && -z $(ls -A "$build/findings/$t") ]]; then
    echo "!! $t: libFuzzer exited with $rc and left no reproducer; log: $log"; status=1
  fi
  for f in "$build/findings/$t"/*; do
    [[ -f $f ]] || continue
    where=$(triage "$t" "$f")
    echo "   $where: $(basename "$f") ($(wc -c <"$f") bytes) -> $f"
    [[ $where == ours ]] && status=1
  done
  [[ $status -eq 0 ]] && echo "   $t: nothing found in our code"
done
if [[ $run_checkpoint -eq 1 ]]; then
  echo "== fuzz_checkpoint_reader: ${seconds} s of random flip lists ($checkpoint_driver)"
  if [[ ! -x $checkpoint_driver ]]; then
    echo "!! fuzz_checkpoint_reader: not built (ninja -C build fuzz_checkpoint_reader)"; status=1
  elif seed=$RANDOM && ! nice "$checkpoint_driver" --seconds "$seconds" --seed "$seed"; then
    echo "!! fuzz_checkpoint_reader: a finding (above); replay: $checkpoint_driver --seconds $seconds --seed $seed"
    status=1
  fi
fi
[[ $status -ne 0 ]] && echo "FAIL: see the reproducers above (replay one: $build/TARGET FILE)"
exit $status
