# Porosity and mean coordination of lognormal powders against the width of their size
# distribution, at a coarse size (1000 µm, where van der Waals does not matter) and two fine
# ones (5 and 20 µm), to show what polydispersity does to a cohesive packing compared with a
# coarse one:
# - particles.size_distribution: lognormal of median d (the size of the grid), geometric
#   standard deviation sigma_g = 1.0, 1.2, 1.5, 2.0, truncated at 2 standard deviations of
#   ln D (sizes within d sigma_g^(+-2): size ratios 1, 2.07, 5.06, 16). sigma_g = 1.0 draws d
#   for every particle and runs the monosized packing to the bit (the reference point).
# - N = 1024 in the paper's 10 d box (d the median): at sigma_g = 2 the largest sphere is 4 d,
#   a quarter of the box width (the box is still wider than twice the neighbour reach,
#   checked by packsim check); the bed is taller at larger widths (the mean sphere volume
#   grows as exp(4.5 ln^2 sigma_g)), so the 2 d sample margins leave more sample there.
# - The time step, the automatic van der Waals cut-off and the at-rest criterion follow the
#   smallest diameter d sigma_g^-2 (engine/README.md "Size distributions"): at sigma_g = 2 the
#   step is 4 times shorter than the monosized one.
# Speed settings: the implicit dashpot at safety factor 0.4 at 5 and 20 µm, the paper's explicit
# scheme at 1000 µm, the at-rest window of 1 sqrt(d/g) (table2_recommended's settings when this
# study was published; they have changed since, docs/measurements.md §3.7).
# Two seeds: (2 sizes x 4 widths + 3 widths at 1000 µm) x 2 seeds = 22 runs. Their cost grows
# fast with the width (the step follows the smallest sphere; the bed takes longer to rest): at
# 5 µm a sigma_g = 2 run takes 7.9x the steps of the monosized one (3.57 M against 0.45 M).
# packstat's size_classes.csv gives N̄ per size class (quintiles by number for a lognormal),
# size_distribution.csv the requested, packed and sampled size distributions.
name: size_distribution
description: >
  Porosity and mean coordination (overall and per size class) of lognormal powders of
  geometric standard deviation 1.0, 1.2, 1.5 and 2.0 (truncated at 2 standard deviations) at
  5 and 20 µm median diameter (1.0 to 1.5 at 1000 µm), N = 1024, two seeds, in
  table2_recommended's speed settings; sigma_g = 1.0 is the monosized packing.
scene: scenes/paper.yaml

grid:
  diameters_um: [5, 20, 1000]
  seeds: [1, 2]
  sweep:
    - diameters_um: [5, 20]
      particles.lognormal.geometric_std: [1.0, 1.2, 1.5, 2.0]
    # sigma_g = 2 at 1000 µm is outside the model: its taller column (the large spheres' volume)
    # drops a sphere 0.40 m onto the floor at 2.8 m/s, and Hertz's law with the paper's soft
    # material (1e7 Pa) compresses it by 0.18 R, where packsim's overlap guard (0.3 R) stops
    # the run as physically unstable (the diagnosis packsim prints). Stiffer spheres or a
    # shorter column would be another scene; left out here.
    - diameters_um: [1000]
      particles.lognormal.geometric_std: [1.0, 1.2, 1.5]

overrides:
  particles.size_distribution: lognormal
  particles.lognormal.truncation_std: 2.0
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

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.001, 1.002, 1.005, 1.01, 1.02, 1.05]   # packstat's default sweep

figures:
  wanted: [fig_size_distribution]   # and the report's size-distribution section

reference:
  checks: []
