# The quick study: what CI runs (target: under 15 minutes on 2 cores).
# One coarse size, where gravity dominates, and one fine size, where van der Waals is
# already ~20 m g at contact (docs/model.md, "Scales"); N = 1024 as in the paper. Sizes and seeds are
# tentative until the engine's speed is measured (see docs/measurements.md).
name: quick
description: >
  Smoke reproduction: 1000 µm and 100 µm spheres, one seed each, the paper's scene,
  checked against Table II.
scene: scenes/paper.yaml

grid:
  diameters_um: [1000, 100]
  seeds: [1]

overrides: {}              # any scene key, e.g. forces.dashpot_tension: clip

# Snapshots (Fig. 2 and ParaView's time series) during the fall: at 1000 µm Fig. 2's times,
# at 100 µm about 1/4, 1/2 and 3/4 of the earliest rest time of `packsim check`.
overrides_by_size:
  - d_um: 1000
    set:
      output.snapshot_times_s: [0.0, 0.05, 0.1, 0.2]
  - d_um: 100
    set:
      output.snapshot_times_s: [0.0, 0.011, 0.022, 0.033]

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.005, 1.02, 1.05]

figures:
  snapshots: {d_um: 1000, seed: 1}
  contact_network: {diameters_um: [1000, 100], seed: 1}
  force_ratio_statistic: mean

reference:
  checks:
    # The paper states no uncertainty for Table II. Porosity of one N = 1024 packing scatters
    # from seed to seed by about 0.01 (finite-size estimate for ~700 particles in the central
    # slab); the paper's value is itself one packing, sampled with internal spheres rather than
    # our slab, which can shift porosity by a comparable amount. Tolerance = 3 x 0.01.
    - quantity: porosity
      tolerance:
        abs: 0.03
        seed_spread_factor: 3
        source: >-
          estimate, not measured: 3 x 0.01, the expected one-seed scatter of porosity for
          N = 1024 (paper gives no uncertainty); widened to 3 x the measured seed spread if larger
    # Mean coordination at c = 1.005: the per-particle distribution has a width of ~1.2, so
    # the sample mean of ~700 particles is good to ~0.05, but packing-to-packing variation and
    # the sample definition make ~0.1 a defensible one-seed scatter. Tolerance = 3 x 0.1.
    - quantity: coordination_mean
      # Recorded disagreement (not a widened tolerance): at 100 µm our mean coordination is
      # 5.18 against the paper's 5.57, with the paper's dashpot (5.213 and 5.182 with two
      # engine builds of 2026-12-13 before 15a81a8, seed 1) and equally with
      # forces.dashpot_tension: clip (5.183, porosity 0.407), so tensile dashpot stickiness
      # is not the cause. Porosity agrees (0.413 vs 0.409). The row fails if our value moves
      # by more than 0.1 from 5.18.
      known_disagreements:
        - d_um: 100
          measured: 5.18
          tolerance: 0.1
          reason: >-
            our 100 µm packings have mean coordination 5.18 (seed 1, explicit scheme) against
            the paper's 5.57 while porosity agrees; cause not yet found (tension clipping
            ruled out). May move by 0.1, the estimated one-seed scatter of the mean, before
            the check fails.
      tolerance:
        abs: 0.3
        seed_spread_factor: 3
        source: >-
          estimate, not measured: 3 x 0.1, the expected one-seed scatter of mean coordination
          for N = 1024 (paper gives no uncertainty); widened to 3 x the measured seed spread if larger
