# The trade-off study, reduced to what CI runs (target: under 6 minutes on 2 cores, build
# included). Same questions as studies/tradeoff.yaml, on far fewer runs:
#   - two sizes where the paper-faithful explicit mode is cheap: 1000 µm (the step is bound
#     by the vdW well / elastic limits) and 100 µm (bound by the explicit dashpot, 3.8e-8 s);
#   - N = 256 instead of 1024, box 5 d instead of 10 d wide, so that N / L^2, the column
#     height (89 d) and the bed depth (~9 d) are the paper's: only the cross-section shrinks
#     (the slab sample holds ~150 particles instead of ~600, so one-seed scatter is ~2x larger);
#   - one seed (no seed spread: the thresholds 0.01 / 0.1 alone decide "within tolerance");
#   - the reference is the explicit scheme at the default settings (not the tightest ones of
#     tradeoff.yaml, which cost 2-3x more steps).
# One step of each other knob (cut-off tolerance at 100 µm, skin and N at 1000 µm, end
# tolerance at both). Missing here, by design (see tradeoff.yaml for them): 1 and 10 µm,
# full sweeps, seed spreads; explicit_sf0.2 at 100 µm (the explicit step there is
# bound by the dashpot, which the safety factor does not scale: it would repeat `explicit`).
name: tradeoff_ci
description: >
  Reduced speed/accuracy trade-off (CI): 1000 and 100 µm, N = 256 in a 5 d box, one seed;
  the explicit (paper-faithful) scheme against the implicit dashpot, at time-step safety
  factors 0.05 and 0.2.
scene: scenes/paper.yaml

grid:
  diameters_um: [1000, 100]
  seeds: [1]

overrides:
  particles.count: 256
  box.width_diameters: 5.0

variants:
  - name: explicit
    description: the paper's scheme at the default settings (the reference)
    knob: integrator.scheme
    value: explicit
    default: true
    set: {integrator.scheme: explicit}
  - name: explicit_sf0.2
    description: explicit, time-step safety factor 0.2
    knob: time_step.safety_factor (explicit)
    value: 0.2
    set: {integrator.scheme: explicit, time_step.safety_factor: 0.2}
    diameters_um: [1000]
    note: >-
      at 100 µm the explicit step is bound by the dashpot limit, which the safety factor
      does not scale: the run would repeat `explicit` step for step
  - name: implicit
    description: implicit (backward-Euler) dashpot, default safety factor 0.05
    knob: integrator.scheme
    value: implicit_dashpot
    set: {integrator.scheme: implicit_dashpot}
  - name: implicit_sf0.2
    description: implicit dashpot, time-step safety factor 0.2
    knob: time_step.safety_factor (implicit)
    value: 0.2
    set: {integrator.scheme: implicit_dashpot, time_step.safety_factor: 0.2}

  # --- the other knobs, one step from the default each (explicit scheme) -------------------
  - name: cutoff_tol1e-2
    description: van der Waals cut-off where |F_v| = 1e-2 m g (default 1e-3)
    knob: van_der_waals.cutoff_force_tolerance
    value: 1.0e-2
    set: {integrator.scheme: explicit, van_der_waals.cutoff_force_tolerance: 1.0e-2}
    diameters_um: [100]
    note: "at 1000 µm van der Waals is ~1e-3 m g at contact, the cut-off changes nothing"
  - name: skin0.4
    description: neighbour skin 0.4 d (default 0.1 d)
    knob: neighbour.skin_diameters
    value: 0.4
    set: {integrator.scheme: explicit, neighbour.skin_diameters: 0.4}
    diameters_um: [1000]
    note: "the skin changes only the wall time (and rounding), one size shows its price"
  - name: end_tol1e-2
    description: end-of-run tolerances 1e-2 (displacement in d, speed in sqrt(g d); default 1e-3)
    knob: end.{displacement,speed}_tolerance
    value: 1.0e-2
    set: {integrator.scheme: explicit, end.displacement_tolerance_diameters: 1.0e-2,
          end.speed_tolerance: 1.0e-2}
  - name: n512
    description: N = 512 in the same 5 d box (a bed twice as deep)
    knob: particles.count
    value: 512
    candidate: false
    set: {integrator.scheme: explicit, particles.count: 512}
    diameters_um: [1000]
    note: "N is part of what is reproduced, not a recommendable speed setting"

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
  checks: []   # a trade-off study compares its variants with each other, not with the paper
