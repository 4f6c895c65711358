# Table II and Figs. 2-12 in the recommended speed settings of the trade-off study (issue 5):
# the implicit dashpot for d <= 100 µm at time-step safety factor 0.2 (measured: at 100 µm
# against the explicit reference in tradeoff_ci, at 10 µm against factor 0.05, at 20 and 100 µm
# in studies/sensitivity.yaml; docs/measurements.md §3), at 1 µm with the contacts' velocity
# predicted with the dashpot impulses (integrator.contact_velocity: predicted_with_dashpot):
# against the explicit reference (bench/reference_1um.sh, N = 369, three seeds) it differs by
# -0.0011 in porosity and +0.021 in mean coordination in 88x fewer steps, where the plain
# prediction at the same factor gives +0.114 and needed factor 0.05 (4x the steps) for +0.011
# (docs/measurements.md §2.7);
# the paper's explicit scheme at its default factor for 200 and 1000 µm (cheap there, and
# factor 0.2 or the implicit scheme was not within tolerance at 1000 µm in tradeoff_ci).
# The implicit dashpot's system is solved by conjugate gradients (studies/dashpot_solver.yaml:
# the packings of Gauss-Seidel within the seed spread at 1 and 10 µm, fewer passes), warm
# started from the last impulses (integrator.dashpot_warm_start, the scene's default since
# 11b44b1). Every other key as table2.yaml. Run time: docs/measurements.md §4.
name: table2_recommended
description: >
  Table II reproduction in the recommended speed settings: nine sizes 1-1000 µm, three seeds,
  N = 1024; implicit dashpot (conjugate-gradient solve) at safety factor 0.2 from 1 to 100 µm
  (at 1 µm with the dashpot-inclusive contact velocity), explicit (the paper's scheme, default
  factor 0.05) at 200 and 1000 µm.
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2, 3]

overrides:
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient
  time_step.safety_factor: 0.2

overrides_by_size:
  - d_um: 1000
    set:
      integrator.scheme: explicit
      time_step.safety_factor: 0.05
      output.snapshot_times_s: [0.0, 0.05, 0.1, 0.2]
  - d_um: 200
    set:
      integrator.scheme: explicit
      time_step.safety_factor: 0.05
  - d_um: 1
    set:
      integrator.contact_velocity: predicted_with_dashpot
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
    # Three seeds give a measured spread s per size; the difference of our 3-seed mean from
    # the paper's single packing then has a standard deviation s sqrt(1 + 1/3). Tolerance =
    # 3 of those, with a floor of 0.01: the one-seed scatter expected for N = 1024, which also
    # covers a spread that three seeds happen to underestimate.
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
