# The factors of the sensitivity screen (studies/sensitivity.yaml, docs/fidelity.md) that
# moved N̄ by more than 0.1 or porosity by more than 0.01 at 20 or 100 µm (and mu_r x 2),
# confirmed with three seeds at four sizes that span the pattern of Table II: 2 and 10 µm
# (ours above the paper), 100 and 1000 µm (below). In the speed settings table2_recommended
# had when this study was published (implicit dashpot, factor 0.4, the dashpot-inclusive
# contact velocity at 2-100 µm; explicit at 1000 µm; the at-rest window 1 sqrt(d/g); the
# default solve tolerance; changed since, docs/measurements.md §3.7), so that its baseline is
# that study's seeds 1-3 at these sizes.
# friction_load_net (|F_n| of Eqs. 6-7 the net force with cohesion), the screen's largest
# effect, runs at 100 and 1000 µm only: under it the friction of a contact held by van der
# Waals vanishes, and a 2 µm bed does not come to rest (seed 1 ran 2.6 times the column's
# fall, 16.2 ms simulated, 2.75 times the baseline's steps, 25 minutes, and still crept at 322
# times the displacement tolerance; docs/fidelity.md). Finite size, one seed at 2 and 100 µm:
# a 20 d box with N = 4096 (box20_n4096) and N = 4096 in the 10 d box (box10_n4096, four
# times as deep). The screen's rows at 100 µm that it did not reach run here with one seed
# (h_min 0.4 nm at 2 µm too); its integrator rows are docs/measurements.md §3 (every size
# against the explicit scheme).
# About 4 hours of one core (132 runs; their wall times summed 240 minutes, 2026-12-22);
# runs resume, so it may run across several sittings:
#   ./run.sh study studies/sensitivity_confirm.yaml
name: sensitivity_confirm
description: >
  The factors that moved N̄ by more than 0.1 or porosity by more than 0.01 in the
  sensitivity screen, with three seeds at 2, 10, 100 and 1000 µm (N = 1024,
  table2_recommended's settings), and the screen's unreached rows with one seed.
scene: scenes/paper.yaml

grid:
  diameters_um: [2, 10, 100, 1000]
  seeds: [1, 2, 3]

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

variants:
  - name: baseline
    description: the recommended settings of table2_recommended at these sizes
    knob: baseline
    value: recommended
    default: true
    set: {}
  - name: initial_porosity_0.85
    description: "initial column porosity 0.85 (0.4x as tall, slower impacts; paper 0.94)"
    knob: initial porosity
    value: 0.85
    set: {initial.porosity: 0.85}
  - name: initial_porosity_0.98
    description: "initial column porosity 0.98 (3x taller, faster impacts; paper 0.94)"
    knob: initial porosity
    value: 0.98
    set: {initial.porosity: 0.98}
  - name: friction_load_elastic_plus_vdw
    description: "|F_n| of Eqs. 6-7 is the elastic part plus the van der Waals pull"
    knob: friction load
    value: elastic + vdW
    set: {forces.friction_load: elastic_plus_vdw}
  - name: hmin_2nm
    description: van der Waals held below h_min = 2 nm (paper 1 nm)
    knob: h_min
    value: 2 nm
    set: {material.min_separation_m: 2.0e-9}
  - name: mu_0.2
    description: sliding friction mu = 0.2 (paper 0.3)
    knob: mu
    value: 0.2
    set: {material.sliding_friction: 0.2}
  - name: mu_r_x2
    description: rolling friction mu_r = 0.004 (x 2)
    knob: mu_r
    value: x2
    set: {material.rolling_friction: 0.004}
  - name: tension_clip
    description: >-
      the dashpot may not pull (F_n clipped at 0; the paper's Eq. 5 lets it), solved by
      Gauss-Seidel (conjugate gradients cannot keep F_n >= 0)
    knob: dashpot tension
    value: clip
    set: {forces.dashpot_tension: clip, integrator.dashpot_solver: gauss_seidel}
  - name: initial_speed_0.05
    description: every particle starts at 0.05 m/s in a random direction (paper at rest)
    knob: initial velocity
    value: 0.05 m/s
    set: {initial.random_speed_m_s: 0.05}

  - name: friction_load_net
    description: "|F_n| of Eqs. 6-7 is the net normal force, van der Waals included"
    knob: friction load
    value: net
    set: {forces.friction_load: net}
    diameters_um: [100, 1000]
    note: "at 2 µm the bed does not come to rest under it (seed 1: 2.6 falls, still creeping at 322 x the displacement tolerance)"
  - name: box20_n4096
    description: box 20 d wide with N = 4096 (same column height and bed depth)
    knob: finite size
    value: 20 d, N 4096
    candidate: false
    set: {box.width_diameters: 20.0, particles.count: 4096}
    diameters_um: [2, 100]
    seeds: [1]

  # --- the screen's rows at 100 µm it did not reach, one seed (h_min 0.4 nm at 2 µm too: the
  # screen reached it at neither size) -----------------------------------------------------
  - name: hmin_0.4nm
    description: van der Waals held below h_min = 0.4 nm (paper 1 nm)
    knob: h_min
    value: 0.4 nm
    set: {material.min_separation_m: 4.0e-10}
    diameters_um: [2, 100]
    seeds: [1]
  - name: vdw_cutoff_1e-2
    description: van der Waals cut off where |F_v| = 1e-2 m g (default 1e-3)
    knob: vdW cut-off tolerance
    value: 1e-2
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-2}
    diameters_um: [100]
    seeds: [1]
  - name: vdw_cutoff_1e-4
    description: van der Waals cut off where |F_v| = 1e-4 m g (default 1e-3)
    knob: vdW cut-off tolerance
    value: 1e-4
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-4}
    diameters_um: [100]
    seeds: [1]
  - name: floor_vdw_off
    description: no van der Waals attraction to the floor
    knob: floor vdW
    value: "off"
    set: {forces.floor.van_der_waals: false}
    diameters_um: [100]
    seeds: [1]
  - name: tangential_linear_spring
    description: a linear tangential spring capped at mu |F_n| instead of the partial-slip Eq. 6
    knob: tangential law
    value: linear spring
    set: {forces.tangential_law: linear_spring}
    diameters_um: [100]
    seeds: [1]
  - name: mu_0.4
    description: sliding friction mu = 0.4 (paper 0.3)
    knob: mu
    value: 0.4
    set: {material.sliding_friction: 0.4}
    diameters_um: [100]
    seeds: [1]
  - name: mu_r_x0.5
    description: rolling friction mu_r = 0.001 (x 0.5; also the arm R-bar between equal spheres)
    knob: mu_r
    value: x0.5
    set: {material.rolling_friction: 0.001}
    diameters_um: [100]
    seeds: [1]
  - name: gamma_n_x0.5
    description: normal damping gamma_n = 1e-5 s (x 0.5)
    knob: gamma_n
    value: x0.5
    set: {material.normal_damping_s: 1.0e-5}
    diameters_um: [100]
    seeds: [1]
  - name: gamma_n_x2
    description: normal damping gamma_n = 4e-5 s (x 2)
    knob: gamma_n
    value: x2
    set: {material.normal_damping_s: 4.0e-5}
    diameters_um: [100]
    seeds: [1]
  - name: Y_x0.1
    description: Young's modulus 1e6 Pa (x 0.1; larger overlaps, longer steps)
    knob: Y
    value: x0.1
    set: {material.youngs_modulus_pa: 1.0e6}
    diameters_um: [100]
    seeds: [1]
  - name: Y_x10
    description: Young's modulus 1e8 Pa (x 10; smaller overlaps, shorter steps)
    knob: Y
    value: x10
    set: {material.youngs_modulus_pa: 1.0e8}
    diameters_um: [100]
    seeds: [1]
  - name: poisson_0.2
    description: Poisson ratio 0.2 (paper 0.29)
    knob: Poisson ratio
    value: 0.2
    set: {material.poisson_ratio: 0.2}
    diameters_um: [100]
    seeds: [1]
  - name: rest_strict
    description: rest criterion ten times stricter (displacement 2e-5 d, speed 1e-4 sqrt(g d))
    knob: rest criterion
    value: x0.1
    set: {end.displacement_tolerance_diameters: 2.0e-5, end.speed_tolerance: 1.0e-4}
    diameters_um: [100]
    seeds: [1]
  - name: box10_n4096
    description: N = 4096 in the 10 d box (a column and bed four times as deep)
    knob: finite size
    value: 10 d, N 4096
    candidate: false
    set: {particles.count: 4096}
    diameters_um: [2, 100]
    seeds: [1]

sensitivity:
  note: the screen's largest effects, confirmed across sizes

tradeoff:
  reference: baseline
  thresholds:
    porosity: 0.01
    coordination_mean: 0.1
  rdf_range_d: [0.8, 3.0]

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.001, 1.002, 1.005, 1.01, 1.02, 1.05]

figures:
  wanted: []

reference:
  require_settled: true
  checks: []
