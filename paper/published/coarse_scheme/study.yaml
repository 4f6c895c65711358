# Which integrator at 200 and 1000 µm: the paper's explicit scheme (default safety factor
# 0.05) against the implicit dashpot at factor 0.4 with the dashpot-inclusive contact
# velocity (table2_recommended's setting), in table2_recommended's own scene (N = 1024, 10 d
# box, the short at-rest window) and five seeds, so the difference is read at the size and
# seed count Table II is published with (docs/measurements.md §3.5). At N = 369 and three
# seeds (studies/step_convergence_coarse.yaml) the implicit scheme's ΔN̄ at 200 µm, +0.058,
# was 2.6 explicit seed std; here it is +0.016.
#
#   ./run.sh study studies/coarse_scheme.yaml   # 20 runs, 585 run-seconds: 5 minutes on 2 cores
#   bench/paired_difference.py results/coarse_scheme explicit implicit_sf0.4_pwd
name: coarse_scheme
description: >
  The paper's explicit scheme against the implicit dashpot at safety factor 0.4 (dashpot-
  inclusive contact velocity) at 200 and 1000 µm, N = 1024, five seeds, the short at-rest
  window.
scene: scenes/paper.yaml

grid:
  diameters_um: [200, 1000]
  seeds: [1, 2, 3, 4, 5]

overrides:
  end.window_sqrt_d_over_g: 1.0
  end.displacement_tolerance_diameters: 2.0e-4

variants:
  - name: explicit
    description: the paper's scheme at its default safety factor 0.05 (the reference)
    knob: integrator.scheme
    value: explicit
    default: true
    set: {integrator.scheme: explicit}
  - name: implicit_sf0.4_pwd
    description: implicit dashpot (conjugate gradients) at safety factor 0.4, contact velocity predicted_with_dashpot
    knob: time_step.safety_factor (implicit, predicted_with_dashpot)
    value: 0.4
    set: {integrator.scheme: implicit_dashpot, integrator.dashpot_solver: conjugate_gradient,
          time_step.safety_factor: 0.4, integrator.contact_velocity: predicted_with_dashpot}
  - name: implicit_sf0.4_pwd_tol1e-3
    description: the same, its solve stopped at tolerance 1e-3 (table2_recommended's setting)
    knob: integrator.dashpot_tolerance (implicit, factor 0.4, predicted_with_dashpot)
    value: 0.001
    set: {integrator.scheme: implicit_dashpot, integrator.dashpot_solver: conjugate_gradient,
          time_step.safety_factor: 0.4, integrator.contact_velocity: predicted_with_dashpot,
          integrator.dashpot_tolerance: 1.0e-3}
  - name: implicit_sf0.6_pwd_tol1e-3
    description: the same at safety factor 0.6
    knob: time_step.safety_factor (implicit, predicted_with_dashpot, tolerance 1e-3)
    value: 0.6
    set: {integrator.scheme: implicit_dashpot, integrator.dashpot_solver: conjugate_gradient,
          time_step.safety_factor: 0.6, integrator.contact_velocity: predicted_with_dashpot,
          integrator.dashpot_tolerance: 1.0e-3}

tradeoff:
  reference: explicit
  thresholds:
    porosity: 0.01
    coordination_mean: 0.1
  rdf_range_d: [0.8, 3.0]

analysis:
  sample: slab
  floor_margin_d: 2.0

figures:
  wanted: []

reference:
  require_settled: true
  checks: []   # compares variants with each other, not with the paper
