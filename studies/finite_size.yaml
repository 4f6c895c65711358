# Is Table II at N = 1024 (the paper's 10 d x 10 d periodic column) converged in the number of
# particles N, by how much is it not, and what does a converged answer cost in wall time?
# Porosity and N̄ at four sizes (2, 20, 100, 1000 µm) by two routes from N = 1024:
# - width route (the column height fixed, N per (10 d)^2 fixed): box width 20 d with
#   N = 4096, 40 d with N = 16384;
# - height route (the width fixed at 10 d): N = 2048, a column and a bed twice as tall.
# The initial column is N (pi/6) d^3 / ((1 - eps0) L^2) tall: 89 d at 10 d / 1024, 20 d / 4096
# and 40 d / 16384, 179 d at 10 d / 2048 (eps0 = 0.94).
# Seeds: the standard error of a mean over n seeds of N particles goes as 1/sqrt(n N), so a
# large N needs fewer: N = 1024 four seeds, 4096 two, 2048 two, 16384 one; at 2 µm, the dearest
# size, 4096 and 2048 one seed each. A one-seed point has
# no seed spread: the report gives it the N = 1024 seed std scaled by sqrt(1024/N), marked as
# an estimate (workflow/scripts/finitesizelib.py).
# N = 16384 at 100 and 1000 µm only: at 2 and 20 µm one run would take about 2300 s and 1050 s
# (below), more than the study's budget allows beside the rest.
# A taller bed than 2048 (N = 4096 at 10 d) would cost about 4 x 2 = 8 times the N = 1024 run
# per seed (about 800 s at 2 µm): not in this study.
#
# Cost, estimated from the wall time of one N = 1024 run in these settings on 2 cores
# (2 µm 100 s, 20 µm 45 s, 100 µm 31 s, 1000 µm 25 s): a run at the same column height costs
# N/1024 times that, times about 1.1 at N = 4096 and 1.45 at N = 16384 (the cost per
# particle-step grows with N); a taller column N/1024 x sqrt(height ratio) = 2.83 times at 2048:
#   size     1024 x 4   4096 x 2   16384 x 1   2048 x 2   total (run-seconds)
#   2 µm       400        440 (x 1)    -          283 (x 1)  1123
#   20 µm      180        396          -          255         831
#   100 µm     124        273         719         175        1291
#   1000 µm    100        220         580         141        1041
#   all        804       1329        1299         854        4286
# 32 runs, about 4300 run-seconds: 36 minutes on 2 cores (one run a core) if the two
# N = 16384 runs (12 and 10 minutes) do not start last (42 minutes if one does); an estimate,
# not yet timed whole. Snakemake starts them first with
#   snakemake --profile profiles/local --config study=studies/finite_size.yaml --prioritize
#     results/finite_size/runs/box.width_diameters~40/particles.count~16384/d_um~{100,1000}/seed~1/packing.h5
#
# Speed settings: the implicit dashpot (conjugate-gradient solve) at safety factor 0.4 with the
# dashpot-inclusive contact velocity up to 100 µm, the paper's explicit scheme at its factor
# 0.05 at 1000 µm, the at-rest window of 1 sqrt(d/g) at the default's creep speed
# (table2_recommended's settings when this study was published; they have changed since,
# docs/measurements.md §3.7); analysis as table2_recommended's: slab sample with 2 d margins,
# contacts at c = 1.005. Without its ParaView snapshots (no figure here reads them; they do not change a
# run's bits).
name: finite_size
description: >
  Finite-size convergence of Table II at 2, 20, 100 and 1000 µm: N = 1024 in the paper's
  10 d box (four seeds) against a wider box at the same column height (20 d, N = 4096, two
  seeds; 40 d, N = 16384, one seed, at 100 and 1000 µm) and a taller column in the same box
  (N = 2048, two seeds), in table2_recommended's speed settings; ε, N̄ and the wall time a
  run at each N.
scene: scenes/paper.yaml

grid:
  diameters_um: [2, 20, 100, 1000]
  seeds: [1, 2, 3, 4]
  sweep:
    - box.width_diameters: [10]          # Table II's N = 1024
      particles.count: [1024]
    - diameters_um: [20, 100, 1000]      # width route
      box.width_diameters: [20]
      particles.count: [4096]
      seeds: [1, 2]
    - diameters_um: [2]                  # width route at 2 µm, the dearest size: one seed
      box.width_diameters: [20]
      particles.count: [4096]
      seeds: [1]
    - diameters_um: [100, 1000]          # width route, dearest point
      box.width_diameters: [40]
      particles.count: [16384]
      seeds: [1]
    - diameters_um: [20, 100, 1000]      # height route
      box.width_diameters: [10]
      particles.count: [2048]
      seeds: [1, 2]
    - diameters_um: [2]                  # height route at 2 µm: one seed
      box.width_diameters: [10]
      particles.count: [2048]
      seeds: [1]

overrides:
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient
  integrator.contact_velocity: predicted_with_dashpot
  time_step.safety_factor: 0.4
  end.window_sqrt_d_over_g: 1.0
  end.displacement_tolerance_diameters: 2.0e-4

overrides_by_size:
  - d_um: 1000
    set:
      integrator.scheme: explicit
      integrator.contact_velocity: predicted
      time_step.safety_factor: 0.05

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.001, 1.002, 1.005, 1.01, 1.02, 1.05]   # packstat's default sweep

figures:
  wanted: [fig_finite_size]   # and the report's finite-size section

reference:
  checks: []
