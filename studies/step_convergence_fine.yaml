# How the implicit scheme's packing converges as the step shrinks at 2, 5 and 10 µm, and
# whether a step twice factor 0.2's (safety factor 0.4, contacts' velocity predicted with the
# dashpot impulses) stays within the trade-off thresholds (docs/measurements.md §3.1).
#
#   ./run.sh study studies/step_convergence_fine.yaml
#
# Why the reference is the implicit scheme at factor 0.05 and not the explicit one: at 2 µm
# the explicit dashpot bound puts a packing at ~4e8 steps (hours a seed even at N = 369); at
# 1 µm, where the explicit reference was run (bench/reference_1um.sh, docs/measurements.md
# §2.7), factor 0.05 with the plain prediction differs from it by -0.0011 in porosity and
# +0.011 in mean coordination (three seeds), ten times inside the thresholds. So this study
# measures the step error of the faster settings against the smallest affordable step, and
# says so; at 10 µm the explicit comparison exists as well (measurements §3).
#
# The scene is bench/reference_1um.sh's: N = 369 in a 6 d box, the paper's particles per unit
# floor area (1024 / (10 d)^2), hence its column height and bed depth; only the cross-section
# shrinks. Three seeds per variant, so a variant within tolerance is also within the
# reference's seed std (docs/workflow.md, "Variants").
#
# Cost (measured: docs/measurements.md §3): about 4600 core-seconds, two thirds of it the
# reference at factor 0.05.
name: step_convergence_fine
description: >
  Step convergence of the implicit dashpot at 2, 5 and 10 µm (N = 369 in a 6 d box, three
  seeds): safety factors 0.2 (table2_recommended) and 0.4 with the dashpot-inclusive contact
  velocity, against factor 0.05.
scene: scenes/paper.yaml

grid:
  diameters_um: [2, 5, 10]
  seeds: [1, 2, 3]

overrides:
  particles.count: 369
  box.width_diameters: 6.0
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient

variants:
  - name: implicit_sf0.05
    description: implicit dashpot at safety factor 0.05, plain contact velocity (the reference)
    knob: time_step.safety_factor
    value: 0.05
    default: true
    set: {time_step.safety_factor: 0.05}
  - name: implicit_sf0.2
    description: implicit dashpot at safety factor 0.2, plain contact velocity
    knob: time_step.safety_factor
    value: 0.2
    set: {time_step.safety_factor: 0.2}
  - name: implicit_sf0.4_pwd
    description: implicit dashpot at safety factor 0.4, contact velocity predicted_with_dashpot
    knob: time_step.safety_factor (predicted_with_dashpot)
    value: 0.4
    set: {time_step.safety_factor: 0.4, integrator.contact_velocity: predicted_with_dashpot}

tradeoff:
  reference: implicit_sf0.05
  baseline: implicit_sf0.2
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
