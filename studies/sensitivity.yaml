# Why our mean coordination numbers differ from the paper's (docs/fidelity.md): one factor at a time
# around the paper's scene, in the recommended speed settings of table2_recommended (implicit
# dashpot, conjugate gradients, time-step safety factor 0.2), N = 1024 in the 10 d box.
#
# The screen: every physics factor with one seed at two sizes that span the pattern of
# Table II — 20 µm, where our N̄ is furthest above the paper's (+0.63), and 100 µm, where it
# is below (−0.33). The baseline runs three seeds, so that every difference has a standard
# error: for a one-seed variant against the three-seed baseline, s sqrt(1 + 1/3), s the
# baseline's seed std. The measurement factors (contact criterion, sample) cost no run: they
# re-analyse the baseline packings (`measurements`). A factor whose effect exceeds the seed
# spread is then confirmed with three seeds at more sizes (studies/sensitivity_confirm.yaml).
#
# Factors that are the same thing for monosized spheres are run once: the rolling-friction arm
# R̄ = R_i R_j/(R_i + R_j) instead of R_i is R/2 between equal spheres, i.e. mu_r x 0.5
# (`mu_r_x0.5`; at the floor R̄ = R_i, unchanged), and a fixed arm is mu_r scaled by size.
#
#   ./run.sh study studies/sensitivity.yaml      (resumes: finished runs are kept)
# Outputs: results/sensitivity/sensitivity/{sensitivity.csv,sensitivity.md},
# results/sensitivity/figures/fig_sensitivity.png, and the report's sensitivity section.
name: sensitivity
description: >
  One-factor-at-a-time sensitivity of porosity and mean coordination to every unstated or
  variable choice of the paper's scene, at 20 and 100 µm (N = 1024, recommended settings).
scene: scenes/paper.yaml

grid:
  diameters_um: [20, 100]
  seeds: [1, 2, 3]

overrides:
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient
  time_step.safety_factor: 0.2

variants:
  - name: baseline
    description: the recommended settings of table2_recommended at these sizes
    knob: baseline
    value: recommended
    default: true
    set: {}

  # --- the time integration (how far the recommended setting is from the paper's) -------
  - name: explicit
    description: the paper's explicit scheme (velocity Verlet), default factor 0.05
    knob: integrator
    value: explicit
    set: {integrator.scheme: explicit, time_step.safety_factor: 0.05}
    seeds: [1]
  - name: implicit_sf0.05
    description: implicit dashpot at time-step safety factor 0.05 (4x smaller steps)
    knob: integrator
    value: implicit sf 0.05
    set: {time_step.safety_factor: 0.05}
    seeds: [1]

  # --- choices the paper leaves open (docs/model.md) ----------------------------------------
  - name: tension_clip
    description: >-
      the dashpot may not pull (F_n clipped at 0; the paper's Eq. 5 lets it), solved by
      Gauss-Seidel (conjugate gradients cannot keep F_n >= 0; studies/dashpot_solver.yaml found
      the two solvers' packings within the seed spread)
    knob: dashpot tension
    value: clip
    set: {forces.dashpot_tension: clip, integrator.dashpot_solver: gauss_seidel}
    seeds: [1]
  - name: hmin_0.4nm
    description: van der Waals held below h_min = 0.4 nm (paper 1 nm)
    knob: h_min
    value: 0.4 nm
    set: {material.min_separation_m: 4.0e-10}
    seeds: [1]
  - name: hmin_2nm
    description: van der Waals held below h_min = 2 nm (paper 1 nm)
    knob: h_min
    value: 2 nm
    set: {material.min_separation_m: 2.0e-9}
    seeds: [1]
  - name: vdw_cutoff_1e-2
    description: van der Waals cut off where |F_v| = 1e-2 m g (default 1e-3)
    knob: vdW cut-off tolerance
    value: 1e-2
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-2}
    seeds: [1]
  - name: vdw_cutoff_1e-4
    description: van der Waals cut off where |F_v| = 1e-4 m g (default 1e-3)
    knob: vdW cut-off tolerance
    value: 1e-4
    set: {van_der_waals.cutoff_force_tolerance: 1.0e-4}
    seeds: [1]
  - name: floor_vdw_off
    description: no van der Waals attraction to the floor
    knob: floor vdW
    value: "off"
    set: {forces.floor.van_der_waals: false}
    seeds: [1]

  - name: friction_load_elastic
    description: "|F_n| of Eqs. 6-7 is the elastic (Hertz) part only, without the dashpot"
    knob: friction load
    value: elastic
    set: {forces.friction_load: elastic}
    seeds: [1]
  - name: friction_load_elastic_plus_vdw
    description: "|F_n| of Eqs. 6-7 is the elastic part plus the van der Waals pull (adhesive models)"
    knob: friction load
    value: elastic + vdW
    set: {forces.friction_load: elastic_plus_vdw}
    seeds: [1]
  - name: friction_load_net
    description: "|F_n| of Eqs. 6-7 is the net normal force, van der Waals included"
    knob: friction load
    value: net
    set: {forces.friction_load: net}
    seeds: [1]
  - name: tangential_linear_spring
    description: a linear tangential spring capped at mu |F_n| instead of the partial-slip Eq. 6
    knob: tangential law
    value: linear spring
    set: {forces.tangential_law: linear_spring}
    seeds: [1]

  # --- material values the paper gives but a reader would vary ----------------------------
  - name: mu_0.2
    description: sliding friction mu = 0.2 (paper 0.3)
    knob: mu
    value: 0.2
    set: {material.sliding_friction: 0.2}
    seeds: [1]
  - name: mu_0.4
    description: sliding friction mu = 0.4 (paper 0.3)
    knob: mu
    value: 0.4
    set: {material.sliding_friction: 0.4}
    seeds: [1]
  - name: mu_r_x0.5
    description: rolling friction mu_r = 0.001 (x 0.5; also the arm R-bar between equal spheres)
    knob: mu_r
    value: x0.5
    set: {material.rolling_friction: 0.001}
    seeds: [1]
  - name: mu_r_x2
    description: rolling friction mu_r = 0.004 (x 2)
    knob: mu_r
    value: x2
    set: {material.rolling_friction: 0.004}
    seeds: [1]
  - name: gamma_n_x0.5
    description: normal damping gamma_n = 1e-5 s (x 0.5)
    knob: gamma_n
    value: x0.5
    set: {material.normal_damping_s: 1.0e-5}
    seeds: [1]
  - name: gamma_n_x2
    description: normal damping gamma_n = 4e-5 s (x 2)
    knob: gamma_n
    value: x2
    set: {material.normal_damping_s: 4.0e-5}
    seeds: [1]
  - name: Y_x0.1
    description: Young's modulus 1e6 Pa (x 0.1; larger overlaps, longer steps)
    knob: Y
    value: x0.1
    set: {material.youngs_modulus_pa: 1.0e6}
    seeds: [1]
  - name: Y_x10
    description: Young's modulus 1e8 Pa (x 10; smaller overlaps, shorter steps)
    knob: Y
    value: x10
    set: {material.youngs_modulus_pa: 1.0e8}
    seeds: [1]
  - name: poisson_0.2
    description: Poisson ratio 0.2 (paper 0.29)
    knob: Poisson ratio
    value: 0.2
    set: {material.poisson_ratio: 0.2}
    seeds: [1]

  # --- how the bed is made -----------------------------------------------------------------
  - name: initial_porosity_0.98
    description: initial column porosity 0.98 (3x taller column, faster impacts; paper 0.94)
    knob: initial porosity
    value: 0.98
    set: {initial.porosity: 0.98}
    seeds: [1]
  - name: initial_porosity_0.85
    description: initial column porosity 0.85 (0.4x as tall; paper 0.94)
    knob: initial porosity
    value: 0.85
    set: {initial.porosity: 0.85}
    seeds: [1]
  - name: initial_speed_0.05
    description: every particle starts at 0.05 m/s in a random direction (paper at rest)
    knob: initial velocity
    value: 0.05 m/s
    set: {initial.random_speed_m_s: 0.05}
    seeds: [1]
  - name: rest_strict
    description: rest criterion ten times stricter (displacement 1e-4 d, speed 1e-4 sqrt(g d))
    knob: rest criterion
    value: x0.1
    set: {end.displacement_tolerance_diameters: 1.0e-4, end.speed_tolerance: 1.0e-4}
    seeds: [1]

  # --- finite size -------------------------------------------------------------------------
  - name: box20_n4096
    description: box 20 d wide with N = 4096 (same column height and bed depth)
    knob: finite size
    value: 20 d, N 4096
    candidate: false
    set: {box.width_diameters: 20.0, particles.count: 4096}
    seeds: [1]
    diameters_um: [100]
    note: four times the cost of a run; measured at 100 µm only

sensitivity:
  note: which unstated choices could explain the gap in N̄ to Table II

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
  checks: []   # the sensitivity table compares variants with the baseline, not with the paper
