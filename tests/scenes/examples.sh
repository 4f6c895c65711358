#!/usr/bin/env bash
# The example scenes of polydisperse powders (scenes/lognormal.yaml, scenes/binary.yaml) run
# to rest and are analysed: a small copy of each (N = 200 in a 5 d box at 1000 µm) settles by
# packsim's at-rest criterion, packstat analyses it, and its size classes show what a size
# distribution does to contacts: the smallest class has fewer contacts a sphere than the largest.
#   examples.sh PACKSIM PACKSTAT SCENES_DIR WORK_DIR
set -euo pipefail
packsim=$1 packstat=$2 scenes=$3 work=$4
rm -rf "$work"; mkdir -p "$work"
fail=0
for name in lognormal binary; do
  out="$work/$name.h5"
  line=$("$packsim" run "$scenes/$name.yaml" -o "$out" --quiet --threads 1 \
           --set particles.count=200 --set box.width_diameters=5 --set particles.diameter_m=1e-3)
  if [[ $line != *"settled after"* ]]; then echo "FAIL $name: did not settle: $line"; fail=1; continue; fi
  "$packstat" "$out" -o "$work/$name" --quiet --floor-margin-d 1 --surface-margin-d 1
  classes="$work/$name/size_classes.csv"
  [[ -f $classes ]] || { echo "FAIL $name: no size_classes.csv"; fail=1; continue; }
  # First and last class's mean coordination: smaller spheres, fewer contacts.
  verdict=$(/usr/bin/python3 - "$classes" "$name" <<'PY'
import sys
import pandas as pd
t = pd.read_csv(sys.argv[1])
col = next(c for c in t.columns if c.startswith("coordination_mean"))
want = {"lognormal": 5, "binary": 2}[sys.argv[2]]
if len(t) != want:
    print(f"FAIL {sys.argv[2]}: {len(t)} size classes, expected {want}")
elif not t[col].iloc[0] < t[col].iloc[-1]:
    print(f"FAIL {sys.argv[2]}: smallest class N = {t[col].iloc[0]:.3f} not below the largest's {t[col].iloc[-1]:.3f}")
else:
    print(f"ok   {sys.argv[2]}: {len(t)} classes, N from {t[col].iloc[0]:.2f} (smallest) to {t[col].iloc[-1]:.2f} (largest)")
PY
)
  echo "$verdict"; [[ $verdict == ok* ]] || fail=1
done
exit $fail
