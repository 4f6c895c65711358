#!/usr/bin/env bash
# Inputs that once hung or crashed, each now a refusal (exit 2) within seconds: packstat -o /
# (and //), a scene or packing that is a FIFO, a checkpoint that is a folder or a link to an
# endless file, bench --from a packing with one huge radius; and a stdout that cannot take
# the summary line (/dev/full) is a failure, not exit 0; a packing annotated with h5py is
# refused as changed (not damaged) and read knowingly with --accept-modified.
source "$(dirname "$0")/lib.sh"
expect() {  # NAME STATUS TEXT COMMAND...: exit STATUS within 5 s and TEXT in stderr
  local name=$1 want=$2 text=$3; shift 3
  local rc; rc=$(status_of timeout 5 "$@")
  why="exit $rc, expected $want: $(head -c 300 err)"; check "$name-exit-$want" test "$rc" = "$want"
  [[ -z $text ]] || { why="'$text' not in: $(head -c 300 err)"; check "$name-names-cause" grep -qF -- "$text" err; }
}
"$packsim" run "$scene" -o p.h5 "${small[@]}" >/dev/null || { echo "setup run failed"; exit 2; }

expect "packstat-output-root" 2 "is the root folder" "$packstat" p.h5 -o / --quiet
expect "packstat-output-root-twice" 2 "is the root folder" "$packstat" p.h5 -o // --quiet
mkfifo fifo.yaml fifo.h5
expect "scene-fifo-check" 2 "is a FIFO, not a scene file" "$packsim" check fifo.yaml
expect "scene-fifo-run" 2 "is a FIFO, not a scene file" "$packsim" run fifo.yaml -o x.h5
expect "packstat-input-fifo" 2 "is not a regular file" "$packstat" fifo.h5 -o tables --quiet
expect "bench-from-fifo" 2 "is a FIFO" "$packsim" bench "$scene" --from fifo.h5 --steps 1
mkdir c.h5.ckpt
expect "checkpoint-folder" 2 "c.h5.ckpt exists and is a folder" "$packsim" run "$scene" -o c.h5 "${small[@]}" --resume
# An endless file behind a link: a FIFO here (no root needed; devices.sh has /dev/zero's kind).
ln -s fifo.h5 l.h5.ckpt
expect "checkpoint-link-to-fifo" 2 "l.h5.ckpt exists and is a symbolic link" "$packsim" run "$scene" -o l.h5 "${small[@]}" --resume

# One radius 1e12 m in an (unsealed) copy of a packing's particles.
/usr/bin/python3 - <<'EOF' || { echo "h5py failed"; exit 2; }
import h5py
with h5py.File("p.h5", "r") as src, h5py.File("huge.h5", "w") as f:
    for k in ("position", "velocity", "angular_velocity", "radius"):
        d = src["particles/" + k][...]
        if k == "radius":
            d[5] = 1e12
        f["particles/" + k] = d
EOF
expect "bench-from-huge-radius" 2 "particle 5 has radius 1e+12 m" "$packsim" bench "$scene" --from huge.h5 --steps 10

# A packing annotated with h5py (one attribute): refused as changed after packsim wrote it,
# not as damaged; analysed knowingly with --accept-modified, to the same tables. A changed
# dataset is refused with the flag too.
"$packstat" p.h5 -o plain --quiet || { echo "packstat on p.h5 failed"; exit 2; }
cp p.h5 annotated.h5 && cp p.h5 edited.h5
/usr/bin/python3 - <<'EOF' || { echo "h5py failed"; exit 2; }
import h5py
with h5py.File("annotated.h5", "a") as f:
    f.attrs["note"] = "sample 3, second try"
with h5py.File("edited.h5", "a") as f:
    f["particles/radius"][0] *= 1.5
EOF
expect "annotated-refused" 2 "changed after packsim wrote it" "$packstat" annotated.h5 -o t1 --quiet
check "annotated-names-the-flag" grep -qF -- "--accept-modified" err
check "annotated-not-called-damaged" bash -c "! grep -q 'damaged' err"
expect "annotated-accepted-knowingly" 0 "" "$packstat" annotated.h5 -o t2 --quiet --accept-modified
check "annotated-same-tables" cmp -s plain/summary.csv t2/summary.csv
expect "edited-data-refused-even-so" 2 "the data of dataset /particles/radius" \
  "$packstat" edited.h5 -o t3 --quiet --accept-modified
# The lines docs/interfaces.md gives for reading a packing with h5py and pandas.
/usr/bin/python3 - <<'EOF' >py.out 2>&1; rc=$?
import h5py, pandas as pd
with h5py.File("p.h5", "r") as f:
    p = f["particles"]
    x = p["position"][...]
    df = pd.DataFrame({"x": x[:, 0], "y": x[:, 1], "z": x[:, 2], "radius": p["radius"][...]})
    length_x = f["box"].attrs["length_x"]; floor = bool(f["box"].attrs["floor"])
assert len(df) == 64 and length_x > 0 and floor
print(df.describe())
EOF
why="$(tail -c 300 py.out)"; check "documented-h5py-pandas-lines" test "$rc" = 0

if [[ -c /dev/full ]]; then  # only written to
  expect "packsim-run-stdout-full" 1 "cannot write to the standard output" \
    bash -c '"$0" run "$1" -o full.h5 --set particles.count=64 --set end.max_time_s=0.01 --quiet >/dev/full' \
    "$packsim" "$scene"
  expect "packsim-check-stdout-full" 1 "cannot write to the standard output" bash -c '"$0" check "$1" >/dev/full' "$packsim" "$scene"
  expect "packstat-stdout-full" 1 "cannot write to the standard output" bash -c '"$0" p.h5 -o tables >/dev/full' "$packstat"
else
  echo "case stdout-full: skipped (no /dev/full)"
fi
finish
