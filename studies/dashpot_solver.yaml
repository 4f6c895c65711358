# The implicit dashpot's two solvers of its coupled per-step system (integrator.dashpot_solver,
# engine/integrate/dashpot_cg.cpp): Gauss-Seidel sweeps (the default, as validated in tradeoff.yaml)
# against preconditioned conjugate gradients, in the implicit dashpot at safety factor 0.2,
# N = 1024, one seed.
# Both stop at the same relative tolerance (1e-6 of the first correction, at most 50 passes);
# the question is whether the packings agree within the trade-off thresholds and what the
# faster solver saves. The difference of one seed is a chaotic divergence, so it is read
# against the seed spread of table2_recommended (docs/measurements.md §1.2, §4).
name: dashpot_solver
description: >
  Gauss-Seidel against conjugate gradients for the implicit dashpot, 1 and 10 µm, N = 1024,
  implicit dashpot at safety factor 0.2, one seed.
scene: scenes/paper.yaml

grid:
  diameters_um: [10, 1]
  seeds: [1]

overrides:
  integrator.scheme: implicit_dashpot
  time_step.safety_factor: 0.2

variants:
  - name: gauss_seidel
    description: Gauss-Seidel sweeps (the default solver)
    knob: integrator.dashpot_solver
    value: gauss_seidel
    default: true
    set: {integrator.dashpot_solver: gauss_seidel}
  - name: conjugate_gradient
    description: conjugate gradients preconditioned by the diagonal
    knob: integrator.dashpot_solver
    value: conjugate_gradient
    set: {integrator.dashpot_solver: conjugate_gradient}

tradeoff:
  reference: gauss_seidel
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
  checks: []
