# Shared by the reliability tests: arguments, a scratch folder, and the case bookkeeping.
# Each test script: NAME.sh PACKSIM PACKSTAT SCENE WORKDIR; one line per case, "ok" or
# "FAIL: why"; the exit status is 1 if any case failed.
set -u
packsim=$(realpath "$1") packstat=$(realpath "$2") scene=$(realpath "$3") work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
cases=0 failed=0
# Small, fast runs: 64 spheres of the paper's scene.
small=(--set particles.count=64 --set end.max_time_s=0.01 --quiet)
pass() { cases=$((cases + 1)); echo "case $1: ok"; }
fail() { cases=$((cases + 1)); failed=$((failed + 1)); echo "case $1: FAIL: $2"; }
# check NAME CONDITION-COMMAND... : the case passes if the command succeeds.
check() { local name=$1; shift; if "$@"; then pass "$name"; else fail "$name" "${why:-$*}"; fi; why=; }
finish() { echo "$(basename "$0"): $cases cases, $failed failed"; [[ $failed -eq 0 ]]; exit $?; }
# Exit status of a command, stderr kept in ERR.
status_of() { "$@" 2>err >out; echo $?; }
# No temporary file of any writer left in the folder.
no_temporaries() { ! ls | grep -q '\.tmp'; }
