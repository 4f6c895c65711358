# Table II and Figs. 2-12 in the recommended speed settings of the trade-off study
# (docs/measurements.md §3), five seeds:
# - every size: the implicit dashpot (conjugate-gradient solve, warm started, stopped at
#   tolerance 1e-3 where the default is 1e-6) at time-step safety factor 0.6, the contacts'
#   velocity predicted with the dashpot impulses (integrator.contact_velocity:
#   predicted_with_dashpot);
# - 1 and 2 µm: the far pairs' van der Waals sum held for 4 steps
#   (van_der_waals.far_update_interval_steps; at 1 µm the far pairs are 10 of a sphere's 12
#   listed pairs).
#   The combination, measured against the paper's explicit scheme (docs/measurements.md §3.7)
#   at 1 µm (bench/reference_1um.sh, N = 369), 2 and 5 µm (N = 207), 10 µm (N = 256) and
#   20-100 µm (N = 369), three seeds each, and at 200 and 1000 µm in this study's own scene
#   (studies/coarse_scheme.yaml, N = 1024, five seeds): within |Δε| <= 0.01 and |ΔN̄| <= 0.1
#   at every size, the largest ΔN̄ +0.096 at 10 µm and -0.084 at 20 µm. Factor 0.6 is the
#   largest of 0.4, 0.6 and 0.8 within those bounds at every size (0.8: +0.103 at 10 µm);
# - every size: the at-rest window 1 sqrt(d/g) at the default's creep speed (displacement
#   2e-4 d per window): the window only decides when a run stops, and a settled bed no longer
#   moves, so the runs end sooner in the same state (studies/rest_window.yaml).
# Every other key as table2.yaml (the paper's explicit scheme at every size: the study to run
# where the paper's own integrator matters). Run time: docs/measurements.md §4.
name: table2_recommended
description: >
  Table II reproduction in the recommended speed settings: nine sizes 1-1000 µm, five seeds,
  N = 1024; implicit dashpot (conjugate-gradient solve) at safety factor 0.6 with the
  dashpot-inclusive contact velocity and the solve's tolerance 1e-3 at every size, the far
  pairs' van der Waals held for 4 steps at 1 and 2 µm; an at-rest window of 1 sqrt(d/g) at the
  default's creep speed.
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2, 3, 4, 5]

overrides:
  integrator.scheme: implicit_dashpot
  integrator.dashpot_solver: conjugate_gradient
  integrator.contact_velocity: predicted_with_dashpot
  time_step.safety_factor: 0.6
  integrator.dashpot_tolerance: 1.0e-3
  end.window_sqrt_d_over_g: 1.0
  end.displacement_tolerance_diameters: 2.0e-4

# ParaView's time series (packing.pvd) of every size: snapshots at about 0, 1/4, 1/2 and 3/4
# of the earliest rest time (`packsim check`: the column's free fall onto its densest bed, then
# one at-rest window), which every run outlasts. Snapshots only read the state: the runs' bits
# do not change. 1000 µm keeps Fig. 2's times (0.05, 0.1, 0.2 s).
overrides_by_size:
  - d_um: 1000
    set:
      output.snapshot_times_s: [0.0, 0.05, 0.1, 0.2]
  - d_um: 200
    set:
      output.snapshot_times_s: [0.0, 0.015, 0.03, 0.045]
  - d_um: 1
    set:
      van_der_waals.far_update_interval_steps: 4
      output.snapshot_times_s: [0.0, 0.001, 0.002, 0.003]
  - d_um: 2
    set:
      van_der_waals.far_update_interval_steps: 4
      output.snapshot_times_s: [0.0, 0.0015, 0.003, 0.0045]
  - d_um: 5
    set:
      output.snapshot_times_s: [0.0, 0.0025, 0.005, 0.0075]
  - d_um: 10
    set:
      output.snapshot_times_s: [0.0, 0.0035, 0.007, 0.01]
  - d_um: 20
    set:
      output.snapshot_times_s: [0.0, 0.005, 0.01, 0.015]
  - d_um: 50
    set:
      output.snapshot_times_s: [0.0, 0.008, 0.015, 0.023]
  - d_um: 100
    set:
      output.snapshot_times_s: [0.0, 0.011, 0.022, 0.033]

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
    #
    # Recorded disagreements (not widened tolerances): the values this study measured, as
    # published in paper/published/table2_recommended/, where they lie outside the tolerance
    # above. Such a row is reported as a known disagreement, with its reason, and fails the
    # check as soon as our value moves from the recorded one by more than its own tolerance:
    # 3 standard errors of the difference of two five-seed means, 3 s sqrt(2/5) with s this
    # study's seed std at that size (what another, equally valid realisation of the five
    # packings would move by; rounded up). So the check passes when the reproduction
    # reproduces itself and fails when a number moves or a run is missing; the report still
    # gives every value against the paper, with our seed spread and with the paper's scatter.
    - quantity: porosity
      known_disagreements:
        - d_um: 5
          measured: 0.6492
          tolerance: 0.014
          reason: >-
            0.649 against the paper's 0.674 with five seeds (seed std 0.007); with three
            seeds the spread was larger and it passed. No setting of the sensitivity screen
            moves 5 µm alone (docs/fidelity.md); nothing is tuned toward the paper.
        - d_um: 50
          measured: 0.4708
          tolerance: 0.007
          reason: >-
            our 50 µm beds are 0.014 looser than the paper's 0.457 (seed std 0.004), while
            20 and 100 µm agree; the sensitivity screen finds no reading of the paper's text
            that closes it (docs/fidelity.md).
      tolerance:
        abs: 0.01
        seed_spread_factor: 3
        source: >-
          measured: 3 x seed std x sqrt(1 + 1/n) over this study's seeds, floor 0.01
          (expected one-seed scatter for N = 1024; the paper gives no uncertainty)
    - quantity: coordination_mean
      # Ours falls smoothly with d; the paper's is not monotone (its 20 µm value lies 0.44
      # below its own Eq. 10). Higher than the paper's below 50 µm, lower from 50 µm up.
      known_disagreements:
        - d_um: 1
          measured: 2.2349
          tolerance: 0.033
          reason: &coordination_gap >-
            the mean coordination at c = 1.005 differs from the paper's Table II at every
            size, ours falling smoothly with d where the paper's is not monotone; the
            sensitivity screen and its confirmation with three seeds (docs/fidelity.md)
            find no reading of the paper's text that closes it at every size, and the
            comparison rests on c = 1.005 matching the paper's unstated counting rule.
        - {d_um: 2, measured: 2.5698, tolerance: 0.036, reason: *coordination_gap}
        - {d_um: 5, measured: 3.5860, tolerance: 0.030, reason: *coordination_gap}
        - {d_um: 10, measured: 4.3916, tolerance: 0.075, reason: *coordination_gap}
        - {d_um: 20, measured: 4.7772, tolerance: 0.034, reason: *coordination_gap}
        - {d_um: 50, measured: 4.9746, tolerance: 0.083, reason: *coordination_gap}
        - {d_um: 100, measured: 5.2326, tolerance: 0.088, reason: *coordination_gap}
        - {d_um: 200, measured: 5.4797, tolerance: 0.109, reason: *coordination_gap}
        - {d_um: 1000, measured: 5.8290, tolerance: 0.042, reason: *coordination_gap}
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
