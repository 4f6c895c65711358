# Table II and Figs. 2-12 in the recommended speed settings of the trade-off study
# (docs/measurements.md §3), five seeds:
# - 1 to 100 µm: the implicit dashpot (conjugate-gradient solve, warm started) at time-step
#   safety factor 0.4, the contacts' velocity predicted with the dashpot impulses
#   (integrator.contact_velocity: predicted_with_dashpot). Measured against the paper's
#   explicit scheme at 1 µm (bench/reference_1um.sh, N = 369), 2 and 5 µm (N = 207),
#   10 µm (N = 256) and 20-100 µm (studies/step_convergence_coarse.yaml, N = 369), three
#   seeds each, and against factor 0.05 at 2-10 µm (studies/step_convergence_fine.yaml):
#   within |Δε| <= 0.01 and |ΔN̄| <= 0.1 at every size, the largest ΔN̄ +0.081 at 5 µm and
#   -0.078 at 20 µm (docs/measurements.md §3);
# - 200 and 1000 µm: the paper's explicit scheme at its default factor 0.05 (cheap there; the
#   implicit factor 0.4 is within 0.01 / 0.1 too, ΔN̄ +0.058 and -0.036, but outside the
#   explicit seeds' std at both);
# - every size: the at-rest window 1 sqrt(d/g) at the default's creep speed (displacement
#   2e-4 d per window): the window only decides when a run stops, and a settled bed no longer
#   moves, so the runs end sooner in the same state (studies/rest_window.yaml).
# Every other key as table2.yaml. Run time: docs/measurements.md §4.
name: table2_recommended
description: >
  Table II reproduction in the recommended speed settings: nine sizes 1-1000 µm, five seeds,
  N = 1024; implicit dashpot (conjugate-gradient solve) at safety factor 0.4 with the
  dashpot-inclusive contact velocity from 1 to 100 µm, explicit (the paper's scheme, default
  factor 0.05) at 200 and 1000 µm; an at-rest window of 1 sqrt(d/g) at the default's creep
  speed.
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2, 3, 4, 5]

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
      output.snapshot_times_s: [0.0, 0.05, 0.1, 0.2]
  - d_um: 200
    set:
      integrator.scheme: explicit
      integrator.contact_velocity: predicted
      time_step.safety_factor: 0.05
  - d_um: 1
    set:
      output.snapshot_times_s: [0.0, 0.002, 0.004, 0.008]

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.001, 1.002, 1.005, 1.01, 1.02, 1.05]   # packstat's default sweep

figures:
  snapshots: {d_um: 1000, seed: 1}
  contact_network: {diameters_um: [1000, 100, 10, 1], seed: 1}
  force_ratio_statistic: mean

reference:
  checks:
    # The seeds give a measured spread s per size; the difference of our n-seed mean from
    # the paper's single packing then has a standard deviation s sqrt(1 + 1/n). Tolerance =
    # 3 of those, with a floor of 0.01: the one-seed scatter expected for N = 1024, which also
    # covers a spread that a few seeds happen to underestimate.
    - quantity: porosity
      tolerance:
        abs: 0.01
        seed_spread_factor: 3
        source: >-
          measured: 3 x seed std x sqrt(1 + 1/n) over this study's seeds, floor 0.01
          (expected one-seed scatter for N = 1024; the paper gives no uncertainty)
    - quantity: coordination_mean
      tolerance:
        abs: 0.1
        seed_spread_factor: 3
        source: >-
          measured: 3 x seed std x sqrt(1 + 1/n) over this study's seeds, floor 0.1
          (expected one-seed scatter for N = 1024; the paper gives no uncertainty)
        # The paper's own scatter, for the second verdict only (it never decides the check).
        reference_std:
          value: 0.20
          source: >-
            the scatter of the paper's Table II about its own Eq. 10 fit at c = 1.005: RMS
            0.16 over the nine sizes, 0.20 with Eq. 10's three fitted parameters counted
            (the 20 µm value alone is 0.44 below it); each Table II value is one packing.
            The paper gives nothing comparable for porosity.
    # The coarse limit: a poured packing of 1000 µm spheres should lie between random dense
    # (0.36) and random loose (0.40) packing, as the paper's 0.378 does.
    - quantity: porosity
      against: coarse_limits
      d_um: [1000]
      tolerance:
        abs: 0.01
        seed_spread_factor: 3
        source: >-
          measured: 3 x seed std x sqrt(1 + 1/n), floor 0.01 (expected one-seed scatter);
          the limits themselves are the literature values the paper quotes
