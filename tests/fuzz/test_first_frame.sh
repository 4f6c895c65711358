#!/usr/bin/env bash
# fuzz/first_frame.awk (the triage of fuzz/run.sh) on saved sanitizer reports: each file in
# reports/ is named <expected verdict>-<what it is>.txt.
set -u
here=$(cd "$(dirname "$0")" && pwd)
rule=$here/../../fuzz/first_frame.awk
fail=0
for report in "$here"/reports/*.txt; do
  name=$(basename "$report")
  want=${name%%-*}
  got=$(awk -f "$rule" < "$report")
  if [[ $got == "$want" ]]; then echo "ok   $name: $got"; else echo "FAIL $name: $got, expected $want"; fail=1; fi
done
exit $fail
