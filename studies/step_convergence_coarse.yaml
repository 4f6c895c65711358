# The implicit scheme's larger steps against the paper's explicit scheme at 20, 50, 100, 200
# and 1000 µm, three seeds each (docs/measurements.md §3.1): where table2_recommended's setting (implicit,
# safety factor 0.2, at 20-100 µm; explicit at 200 and 1000 µm) stands, and what factor 0.4
# with the dashpot-inclusive contact velocity would cost.
#
#   ./run.sh study studies/step_convergence_coarse.yaml
#
# Here the explicit scheme is affordable as the reference (dt 2.1e-9 s at 20 µm, 1.1e-8 s at
# 50 µm, 3.8e-8 s at 100 µm, dashpot-bound; the van der Waals well at 200 and 1000 µm), unlike at 1-10 µm
# (studies/step_convergence_fine.yaml measures those against factor 0.05). The CI form of this
# comparison (tradeoff_ci) has one seed at N = 256, whose scatter is about the thresholds
# themselves; three seeds give the reference a seed std, which a variant within tolerance
# must also be within (docs/workflow.md, "Variants").
#
# The scene is bench/reference_1um.sh's: N = 369 in a 6 d box, the paper's particles per unit
# floor area (1024 / (10 d)^2), hence its column height and bed depth; only the cross-section
# shrinks (the slab sample holds about 300 particles).
#
# Cost (measured: docs/measurements.md §3): most of it the explicit 20 and 50 µm references.
name: step_convergence_coarse
description: >
  The implicit dashpot at safety factors 0.2 and 0.4 (the latter with the dashpot-inclusive
  contact velocity) against the paper's explicit scheme at 20, 50, 100, 200 and 1000 µm
  (N = 369 in a 6 d box, three seeds).
scene: scenes/paper.yaml

grid:
  diameters_um: [20, 50, 100, 200, 1000]
  seeds: [1, 2, 3]

overrides:
  particles.count: 369
  box.width_diameters: 6.0

variants:
  - name: explicit
    description: the paper's scheme at the default settings (the reference)
    knob: integrator.scheme
    value: explicit
    default: true
    set: {integrator.scheme: explicit}
  - name: implicit_sf0.2
    description: implicit dashpot (conjugate gradients) at safety factor 0.2, plain contact velocity
    knob: time_step.safety_factor (implicit)
    value: 0.2
    set: {integrator.scheme: implicit_dashpot, integrator.dashpot_solver: conjugate_gradient,
          time_step.safety_factor: 0.2}
  - name: implicit_sf0.4_pwd
    description: implicit dashpot (conjugate gradients) at safety factor 0.4, contact velocity predicted_with_dashpot
    knob: time_step.safety_factor (implicit, predicted_with_dashpot)
    value: 0.4
    set: {integrator.scheme: implicit_dashpot, integrator.dashpot_solver: conjugate_gradient,
          time_step.safety_factor: 0.4, integrator.contact_velocity: predicted_with_dashpot}

tradeoff:
  reference: explicit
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
