#!/usr/bin/env bash
# Regenerates the seed corpus of fuzz/corpus/ (the seeds are committed; run this only to change
# them). Needs the fuzz build (fuzz/run.sh --build-only, or build-fuzz/ from fuzz/README.md).
# Regression inputs found by fuzzing (corpus/*/crash-*, named by what they were) are kept as is.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
r=$here/corpus/fuzz_packing_reader
s=$here/corpus/fuzz_scene_parser
mkdir -p "$r" "$s"

# Packing reader: the text fixture, small text packings good and bad, HDF5 seeds, truncations.
cp "$root/tests/analysis/data/fcc_4x4x8.txt" "$r/text_fcc_4x4x8.txt"
head -c 2000 "$root/tests/analysis/data/fcc_4x4x8.txt" > "$r/text_fcc_truncated.txt"
printf 'box 4 4\n0.5 0.5 0.5 0.5\n1.5 0.5 0.5 0.5\n2 2 1.2 0.5\n' > "$r/text_small.txt"
printf '# comment\nbox 4 4 # trailing\n\n-0.5 4.5 0.5 0.5\n' > "$r/text_wrap.txt"
printf '0.5 0.5 0.5 0.5\n' > "$r/text_nobox.txt"
printf 'box 4 4\n0.5 0.5 0.5 -0.5\n' > "$r/text_negative_radius.txt"
printf 'box 4 4\n0.5 nan 0.5 0.5\n' > "$r/text_nan.txt"
printf 'box 4 4\n1 2 three 0.5\n' > "$r/text_nonnumeric.txt"
printf 'box 4 4\nbox 4 4\n' > "$r/text_two_boxes.txt"
"$build/make_seed_h5" "$r"
for k in 8 100 512 1024 2048; do head -c "$k" "$r/tiny.h5" > "$r/tiny_truncated_$k.h5"; done
# A sealed packing as packsim writes it (engine/io/file_integrity.hpp: the checksum header first).
"${PACKSIM:-$root/build/engine/packsim}" run "$root/scenes/paper.yaml" -o "$r/sealed_packsim_16.h5" --quiet \
  --set particles.count=16 --set box.width_diameters=4 --set end.max_time_s=0.002 >/dev/null
rm -f "$r"/sealed_packsim_16*.vtp "$r/sealed_packsim_16.pvd"  # its ParaView files

# Scene parser: the paper's scene, its variants, and bad ones.
cp "$root/scenes/paper.yaml" "$s/paper.yaml"
printf '' > "$s/empty.yaml"
printf 'particles:\n  diameter_m: 1.0e-6\n  count: 64\nrun:\n  seed: 3\n' > "$s/small_1um.yaml"
printf 'van_der_waals:\n  cutoff_gap_m: 1e-7\ntime_step:\n  value_s: 1e-8\nend:\n  window_s: 0.1\noutput:\n  snapshot_times_s: [0.0, 0.5, 1.0]\n  timeseries_interval_s: 0.01\n' > "$s/explicit_autos.yaml"
printf 'forces:\n  particle:\n    van_der_waals: false\n  floor: {normal: true, rolling: false}\n  dashpot_tension: clip\nintegrator: {contact_velocity: half_step}\n' > "$s/flow_style.yaml"
printf 'material:\n  poisson_ratio: 0.5\n' > "$s/bad_poisson.yaml"
printf 'particles:\n  diameter_m: -1e-6\n' > "$s/bad_negative_diameter.yaml"
printf 'material:\n  density_kg_m3: .nan\n' > "$s/bad_nan.yaml"
printf 'particles:\n  count: 1e9\n' > "$s/bad_count.yaml"
printf 'particles:\n  colour: red\n' > "$s/bad_unknown_key.yaml"
printf 'box: [1, 2]\n' > "$s/bad_section_type.yaml"
printf 'material: {density_kg_m3: [1, 2]}\n' > "$s/bad_value_type.yaml"
printf 'a: [unclosed\n' > "$s/bad_yaml.yaml"
printf 'run:\n  seed: 1\n\0run.seed=7\nparticles.diameter_m=1e-5\nbox.width_diameters=auto\n' > "$s/with_overrides.bin"
printf '{}\0output.snapshot_times_s=[0.1, 0.2]\nend.window_s=auto\n' > "$s/overrides_only.bin"
echo "corpus written under $here/corpus"
