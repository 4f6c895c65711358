# A study of one's own, as small as a scene gets: two sizes outside Table II, N = 128 in a
# 5 d box, one seed, minutes on one core. Its slab sample (2 d from the floor and from the
# free surface) is thin or empty at the coarse size, so every figure must draw with empty
# samples; tests/workflow/test_figures.py draws every figure on packstat files of such a study.
name: smoke_small
description: >
  Smoke study of one's own: 500 µm and 3 µm spheres, N = 128 in a 5 d box, one seed; sizes
  with no Table II value.
scene: scenes/paper.yaml

grid:
  diameters_um: [500, 3]
  seeds: [1]

overrides:
  particles.count: 128
  box.width_diameters: 5.0

overrides_by_size:
  - d_um: 500
    set:
      output.snapshot_times_s: [0.0, 0.05, 0.1]
  # The explicit scheme must resolve the overdamped dashpot at 3 µm (tiny steps); the
  # implicit dashpot of table2_recommended.yaml keeps the run to minutes.
  - d_um: 3
    set:
      integrator.scheme: implicit_dashpot
      integrator.dashpot_solver: conjugate_gradient
      time_step.safety_factor: 0.2
      output.snapshot_times_s: [0.0, 0.002, 0.004, 0.006]   # ~1/4 .. 3/4 of the earliest rest time

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.005, 1.02, 1.05]

figures:
  snapshots: {d_um: 500, seed: 1}
  contact_network: {diameters_um: [500, 3], seed: 1}
  force_ratio_statistic: mean

reference:
  checks:
    - quantity: porosity
      tolerance:
        abs: 0.03
        source: >-
          estimate, not measured: 3 x 0.01, the expected one-seed scatter of porosity for
          N = 1024 (this study has no size with a Table II value)
