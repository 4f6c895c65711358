# What a shorter at-rest window costs: table2_recommended's settings with the default window
# (5 sqrt(d/g), displacement 1e-3 d) against a window of 1 sqrt(d/g) at the same creep speed
# (displacement 2e-4 d), at every Table II size, three seeds (docs/measurements.md §3.2).
#
#   ./run.sh study studies/rest_window.yaml
#   bench/paired_difference.py results/rest_window window5 window1   # seed by seed
#
# The window only reads positions (engine/README.md, "At rest"; test_rest_window): a window1
# run is its window5 run cut earlier, so every difference is what the bed did between the two
# stops, free of seed scatter, and the steps speed-up is the run time the longer window spends
# watching a bed at rest (bench/quiet_fraction.py measures how still it is). The speed test
# (1e-3 sqrt(g d) at the window's end) is the same in both.
#
# The scene is bench/reference_1um.sh's: N = 369 in a 6 d box, the paper's particles per unit
# floor area; the settings are table2_recommended's per size (implicit dashpot, conjugate
# gradients, factor 0.4 with the dashpot-inclusive contact velocity, 1-100 µm; the explicit
# scheme at 200 and 1000 µm).
name: rest_window
description: >
  The at-rest window of 5 sqrt(d/g) (default) against 1 sqrt(d/g) at the same creep speed, in
  table2_recommended's settings at the nine Table II sizes (N = 369 in a 6 d box, three seeds).
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2, 3]

overrides:
  particles.count: 369
  box.width_diameters: 6.0
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient
  integrator.contact_velocity: predicted_with_dashpot
  time_step.safety_factor: 0.4

overrides_by_size:
  - d_um: 200
    set: {integrator.scheme: explicit, integrator.contact_velocity: predicted, time_step.safety_factor: 0.05}
  - d_um: 1000
    set: {integrator.scheme: explicit, integrator.contact_velocity: predicted, time_step.safety_factor: 0.05}

variants:
  - name: window5
    description: the default at-rest window, 5 sqrt(d/g), displacement 1e-3 d (the reference)
    knob: end.window_sqrt_d_over_g
    value: 5.0
    default: true
    set: {end.window_sqrt_d_over_g: 5.0, end.displacement_tolerance_diameters: 1.0e-3}
  - name: window1
    description: a window of 1 sqrt(d/g) at the same creep speed, displacement 2e-4 d
    knob: end.window_sqrt_d_over_g
    value: 1.0
    set: {end.window_sqrt_d_over_g: 1.0, end.displacement_tolerance_diameters: 2.0e-4}

tradeoff:
  reference: window5
  thresholds:
    porosity: 0.01
    coordination_mean: 0.1
  rdf_range_d: [0.8, 3.0]

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.005]

figures:
  wanted: []

reference:
  require_settled: true
  checks: []   # compares variants with each other, not with the paper
