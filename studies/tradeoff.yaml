# The speed/accuracy trade-off (docs/measurements.md §3): what each speed knob costs in accuracy, measured.
#
#   snakemake --profile profiles/local --config study=studies/tradeoff.yaml
#
# Design. The reference is the paper-faithful explicit scheme at the most accurate settings
# (study `overrides` below): time-step safety factor 0.02, van der Waals cut-off tolerance
# 1e-5 (the cut-off gap where |F_v| = 1e-5 m g), end-of-run tolerances 1e-4 (displacement, in
# d, and speed, in sqrt(g d)), the default skin 0.1 d and the paper's N = 1024. Each variant
# changes ONE knob from there (`knob`, `value`; `default: true` marks the engine's default
# setting of that knob), so its differences from the reference are that knob's price. A few
# `combined` variants put several knobs at once where a user would (all defaults; implicit
# with all defaults; implicit at safety factor 0.2). The reference is also the default of the
# skin and N knobs (0.1 d, 1024), so on those curves the default is the reference point.
#
# What is NOT compared, and why (each variant's `note` repeats it; the table lists it):
#   - Explicit at 1 µm: the explicit dashpot binds the step at 5.5e-12 s (engine/README.md,
#     "Time step"), ~1e9 steps a packing: infeasible. So there is no reference at 1 µm and no
#     error can be measured there; only the implicit variants run at 1 µm, and the table
#     reports their porosity, coordination, steps and wall time without a difference. (Their
#     steps against the explicit mode's are therefore not measured here either; the
#     1 µm comparison with the explicit scheme is measured against explicit runs at N = 369 in a 6 d box, outside
#     the workflow: bench/reference_1um.sh, docs/measurements.md §2.)
#   - 10 µm runs at N = 256 in a 5 d box (N / L^2, column height and bed depth as the paper's;
#     ~4x cheaper per step), for every variant, so that the explicit reference (dt = 6.0e-10 s,
#     dashpot-bound) is affordable. The N knob is therefore not swept at 10 µm (its reference
#     is already N = 256), nor the skin (explicit 10 µm runs are the dearest of the study and
#     the skin changes only the wall time).
#   - The safety factor in the explicit scheme at 10 µm: the reference's step is already the
#     dashpot bound, which the factor does not scale: every factor would repeat the reference
#     step for step. At 100 µm factors >= 0.035 all hit the dashpot bound 3.8e-8 s, so only
#     0.05 runs there; 0.1 and 0.2 run at 1000 µm only.
#   - 1 µm, van der Waals cut-off: the reference tolerance 1e-5 puts the cut-off at 17 d, which
#     needs a box > 37 d wide (the box must exceed twice the list reach); at 1 µm every run
#     uses the default 1e-3 (cut-off 1.7 d, fits the 10 d box) and the cut-off is not swept.
#   - (Implicit safety factors 0.1 and 0.2 at 1 µm were unstable while the implicit dashpot
#     was a single Gauss-Seidel sweep; with the converged sweeps factor 0.2 settles a 512-
#     particle 1 µm bed: docs/measurements.md §1.1.)
#   - Time-step safety factors above 0.2 in the implicit scheme: a run past stability stops
#     with exit status 3 and would stop the workflow; measure them by hand first
#     (`packsim run ... --set time_step.safety_factor=0.4`) before adding them here.
#
# Cost: not measured as a whole. Rough estimate from the engine's ~130-150 ns per
# particle-step on one free core: 1000 and 100 µm runs minutes each, explicit 10 µm (N = 256)
# about half an hour each, implicit 1 µm (N = 1024) from ~15 min (factor 0.2) to ~2 h (0.02);
# ~190 runs, a few tens of core-hours. Use the SLURM profile. The CI form is tradeoff_ci.yaml.
name: tradeoff
description: >
  Speed against accuracy: d = 1, 10, 100, 1000 µm, three seeds; each speed knob (integrator
  scheme, time-step safety factor, van der Waals cut-off tolerance, neighbour skin, end-of-run
  tolerance, N) swept around its default with the others at their most accurate setting,
  compared with the paper-faithful explicit scheme at those settings.
scene: scenes/paper.yaml

grid:
  diameters_um: [1000, 100, 10, 1]
  seeds: [1, 2, 3]

overrides:                  # the most accurate settings: the reference, and every variant's base
  integrator.scheme: explicit
  time_step.safety_factor: 0.02
  van_der_waals.cutoff_force_tolerance: 1.0e-5
  end.displacement_tolerance_diameters: 1.0e-4
  end.speed_tolerance: 1.0e-4

overrides_by_size:          # applied before each variant's own `set`
  - d_um: 10                # explicit reference affordable: N = 256, same N / L^2 as the paper
    set:
      particles.count: 256
      box.width_diameters: 5.0
  - d_um: 1                 # the tightest cut-off that fits a 10 d box (see above)
    set:
      van_der_waals.cutoff_force_tolerance: 1.0e-3

variants:
  # --- the reference -----------------------------------------------------------------------
  - name: reference
    description: explicit (paper-faithful) at the most accurate settings
    set: {}
    diameters_um: [1000, 100, 10]
    note: >-
      explicit at 1 µm is infeasible: the dashpot binds the step at 5.5e-12 s, ~1e9 steps a
      packing

  # --- integrator scheme -------------------------------------------------------------------
  - name: implicit
    knob: integrator.scheme
    value: implicit_dashpot
    set: {integrator.scheme: implicit_dashpot}

  # --- time-step safety factor, explicit scheme (default 0.05) ----------------------------
  - name: explicit_sf0.05
    knob: time_step.safety_factor (explicit)
    value: 0.05
    default: true
    set: {time_step.safety_factor: 0.05}
    diameters_um: [1000, 100]
    note: >-
      at 10 µm the explicit step is the dashpot bound at any factor (as the reference's):
      the run would repeat the reference
  - name: explicit_sf0.1
    knob: time_step.safety_factor (explicit)
    value: 0.1
    set: {time_step.safety_factor: 0.1}
    diameters_um: [1000]
    note: >-
      at 100 and 10 µm the explicit step at this factor is the dashpot bound: the run would
      repeat explicit_sf0.05 (100 µm) or the reference (10 µm)
  - name: explicit_sf0.2
    knob: time_step.safety_factor (explicit)
    value: 0.2
    set: {time_step.safety_factor: 0.2}
    diameters_um: [1000]
    note: >-
      at 100 and 10 µm the explicit step at this factor is the dashpot bound: the run would
      repeat explicit_sf0.05 (100 µm) or the reference (10 µm)

  # --- time-step safety factor, implicit scheme (the step the implicit dashpot allows) ----
  - name: implicit_sf0.05
    knob: time_step.safety_factor (implicit)
    value: 0.05
    default: true
    set: {integrator.scheme: implicit_dashpot, time_step.safety_factor: 0.05}
  - name: implicit_sf0.1
    knob: time_step.safety_factor (implicit)
    value: 0.1
    set: {integrator.scheme: implicit_dashpot, time_step.safety_factor: 0.1}
  - name: implicit_sf0.2
    knob: time_step.safety_factor (implicit)
    value: 0.2
    set: {integrator.scheme: implicit_dashpot, time_step.safety_factor: 0.2}

  # --- van der Waals cut-off tolerance (default 1e-3) --------------------------------------
  - name: cutoff_tol1e-4
    knob: van_der_waals.cutoff_force_tolerance
    value: 1.0e-4
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-4}
    diameters_um: [1000, 100, 10]
    note: &cutoff_note >-
      not at 1 µm: no explicit reference there, and the cut-off is held at 1e-3 (the
      tightest that fits the 10 d box)
  - name: cutoff_tol1e-3
    knob: van_der_waals.cutoff_force_tolerance
    value: 1.0e-3
    default: true
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-3}
    diameters_um: [1000, 100, 10]
    note: *cutoff_note
  - name: cutoff_tol1e-2
    knob: van_der_waals.cutoff_force_tolerance
    value: 1.0e-2
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-2}
    diameters_um: [1000, 100, 10]
    note: *cutoff_note

  # --- far-pair update interval (default 1: every step) -------------------------------------
  # Far pairs exist only where the van der Waals cut-off exceeds the skin (d <= ~10 µm; at
  # 10 µm a thin band, gaps 0.1-0.12 d): elsewhere the knob changes nothing. At 1 µm, where
  # it pays, its price is measured against the explicit reference of bench/reference_1um.sh.
  - name: far_every4
    knob: van_der_waals.far_update_interval_steps
    value: 4
    set: {van_der_waals.far_update_interval_steps: 4}
    diameters_um: [10]
    note: &far_note >-
      only at 10 µm: no far pairs at 100 and 1000 µm (cut-off < skin), no explicit reference
      here at 1 µm (bench/reference_1um.sh prices it there)
  - name: far_every16
    knob: van_der_waals.far_update_interval_steps
    value: 16
    set: {van_der_waals.far_update_interval_steps: 16}
    diameters_um: [10]
    note: *far_note

  # --- neighbour skin (default 0.1 d = the reference's) ------------------------------------
  - name: skin0.05
    knob: neighbour.skin_diameters
    value: 0.05
    set: {neighbour.skin_diameters: 0.05}
    diameters_um: [1000, 100]
    note: &skin_note >-
      not at 10 µm (explicit runs there are the dearest; the skin changes only the wall
      time) nor at 1 µm (no explicit reference)
  - name: skin0.2
    knob: neighbour.skin_diameters
    value: 0.2
    set: {neighbour.skin_diameters: 0.2}
    diameters_um: [1000, 100]
    note: *skin_note
  - name: skin0.4
    knob: neighbour.skin_diameters
    value: 0.4
    set: {neighbour.skin_diameters: 0.4}
    diameters_um: [1000, 100]
    note: *skin_note

  # --- end-of-run tolerance (default 1e-3 for both the displacement and the speed test) ----
  - name: end_tol1e-3
    knob: end.{displacement,speed}_tolerance
    value: 1.0e-3
    default: true
    set: {end.displacement_tolerance_diameters: 1.0e-3, end.speed_tolerance: 1.0e-3}
    diameters_um: [1000, 100, 10]
    note: &end_note "not at 1 µm: no explicit reference there"
  - name: end_tol1e-2
    knob: end.{displacement,speed}_tolerance
    value: 1.0e-2
    set: {end.displacement_tolerance_diameters: 1.0e-2, end.speed_tolerance: 1.0e-2}
    diameters_um: [1000, 100, 10]
    note: *end_note

  # --- N (default 1024 = the reference's); the box keeps the paper's N / L^2 ---------------
  # Not recommendable (candidate: false): N is part of what is reproduced (Table II is for
  # N = 1024 beds); the sweep measures the finite-size error a smaller bed would add.
  - name: n256
    knob: particles.count
    value: 256
    candidate: false
    set: {particles.count: 256, box.width_diameters: 5.0}
    diameters_um: [1000, 100]
    note: &n_note >-
      not at 10 µm (its reference is already N = 256) nor at 1 µm (no explicit reference)
  - name: n512
    knob: particles.count
    value: 512
    candidate: false
    set: {particles.count: 512, box.width_diameters: 7.0710678}
    diameters_um: [1000, 100]
    note: *n_note
  - name: n2048
    knob: particles.count
    value: 2048
    candidate: false
    set: {particles.count: 2048, box.width_diameters: 14.142136}
    diameters_um: [1000, 100]
    note: *n_note

  # --- combinations a user would run --------------------------------------------------------
  - name: defaults
    description: explicit with every knob at its default (what table2.yaml runs today)
    knob: combined
    value: explicit defaults
    set: &defaults
      time_step.safety_factor: 0.05
      van_der_waals.cutoff_force_tolerance: 1.0e-3
      end.displacement_tolerance_diameters: 1.0e-3
      end.speed_tolerance: 1.0e-3
    diameters_um: [1000, 100, 10]
    note: "explicit at 1 µm is infeasible (~1e9 steps)"
  - name: implicit_defaults
    description: implicit dashpot, every other knob at its default
    knob: combined
    value: implicit defaults
    set:
      <<: *defaults
      integrator.scheme: implicit_dashpot
  - name: implicit_fast
    description: implicit dashpot at safety factor 0.2, every other knob at its default
    knob: combined
    value: implicit sf 0.2
    set:
      <<: *defaults
      integrator.scheme: implicit_dashpot
      time_step.safety_factor: 0.2

tradeoff:
  reference: reference
  baseline: defaults        # speed-ups are also quoted against today's default settings
  thresholds:               # porosity within 0.01, mean coordination within 0.1
    porosity: 0.01
    coordination_mean: 0.1
  rdf_range_d: [0.8, 3.0]

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.005]

figures:                    # of the reference variant (1000, 100, 10 µm)
  wanted: [fig04_porosity_vs_size, fig05_rdf, fig08_coordination]

reference:
  require_settled: true
  checks: []   # the variants are compared with each other; table2.yaml checks the paper
