# The full reproduction of Table II and Figs. 2-12: all nine sizes of the paper, three seeds,
# the critical-separation sweep of Fig. 9. However long it takes (see docs/measurements.md §4 for
# the measured cost per size).
name: table2
description: >
  Full reproduction of Yang, Zou & Yu (2000): nine sizes 1-1000 µm, three seeds each,
  N = 1024, the paper's scene; Table II, Figs. 2-12, Eq. 10 and Eq. 13 fits.
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2, 3]

overrides: {}

# ParaView's time series (packing.pvd) of every size: snapshots at about 0, 1/4, 1/2 and 3/4
# of the earliest rest time (`packsim check`: the column's free fall onto its densest bed, then
# one at-rest window), which every run outlasts; 1 µm keeps its earlier times. Snapshots only read the state: the runs' bits
# do not change. 1000 µm keeps Fig. 2's times (0.05, 0.1, 0.2 s).
overrides_by_size:
  - d_um: 1000
    set:
      output.snapshot_times_s: [0.0, 0.05, 0.1, 0.2]
  - d_um: 1
    set:
      output.snapshot_times_s: [0.0, 0.002, 0.004, 0.008]
  - d_um: 2
    set:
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
  - d_um: 200
    set:
      output.snapshot_times_s: [0.0, 0.015, 0.03, 0.045]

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
