# Porosity and mean coordination against the van der Waals / gravity force ratio, reached by
# three routes, so that the routes overlap in force ratio and the paper's claim (Eq. 13,
# Fig. 12: porosity is a function of the force ratio) can be tested at a fixed size:
# - size: the nine sizes of Table II at the paper's Hamaker constant and density;
# - the Hamaker constant H_a x 0.1, x 0.316, x 1, x 3.16, x 10 at 10 and 100 µm (the ratio
#   is proportional to H_a: x 10 at 10 µm stands where ~3 µm does, x 0.1 at 100 µm where
#   ~300 µm does);
# - the density rho x 0.25, x 0.5, x 1, x 2, x 4 at 10 and 100 µm (the ratio goes as 1/rho).
# Speed settings: the implicit dashpot at safety factor 0.4 from 1 to 100 µm, the paper's
# explicit scheme at 200 and 1000 µm, the at-rest window of 1 sqrt(d/g) (table2_recommended's
# settings when this study was published; they have changed since, docs/measurements.md
# §3.7); N = 1024 as in the paper, so the size route is Table II's scene.
# Cost: 25 points, two seeds, 50 runs. From table2_recommended's wall times per run (one
# core: 10.7 minutes a seed for the nine sizes) and the routes' 16 extra runs at 10 and
# 100 µm (about 14 minutes a seed: a larger H_a costs what a finer size does, a smaller rho
# shortens the step as rho^0.4), about 50 core-minutes: ~30 minutes on 2 cores. Two seeds
# give a seed std from two packings only (a rough error: the size route's five-seed values
# are table2_recommended's); more seeds cost 25 core-minutes each.
# Nothing here is checked against the paper (no reference.checks): Table II's values are
# listed beside the rows at the paper's own H_a and rho. The aggregate
# (summary_by_size.csv) has one row per point: material.hamaker_j, material.density_kg_m3,
# d_um, then porosity, mean coordination and the force ratios chi_v (Eq. 11) and chi'_v
# (Eq. 12), mean and geometric mean over the sample, each with its seed mean and std.
name: force_ratio
description: >
  Porosity and mean coordination against the van der Waals / gravity force ratio by three
  routes: the nine sizes of Table II; the Hamaker constant x 0.1 to x 10 at 10 and 100 µm;
  the density x 0.25 to x 4 at 10 and 100 µm. N = 1024, two seeds, in table2_recommended's
  speed settings.
scene: scenes/paper.yaml

grid:
  diameters_um: [1, 2, 5, 10, 20, 50, 100, 200, 1000]
  seeds: [1, 2]
  sweep:
    # The size route: the paper's H_a and rho (scenes/paper.yaml) at every size.
    - material.hamaker_j: [6.5e-20]
      material.density_kg_m3: [2500]
    # The Hamaker route: H_a x 10^(-1, -1/2, 0, 1/2, 1).
    - diameters_um: [10, 100]
      material.hamaker_j: [6.5e-21, 2.05548e-20, 6.5e-20, 2.05548e-19, 6.5e-19]
      material.density_kg_m3: [2500]
    # The density route: rho x 2^(-2 .. 2).
    - diameters_um: [10, 100]
      material.hamaker_j: [6.5e-20]
      material.density_kg_m3: [625, 1250, 2500, 5000, 10000]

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
  - d_um: 200
    set:
      integrator.scheme: explicit
      integrator.contact_velocity: predicted
      time_step.safety_factor: 0.05

analysis:
  sample: slab
  floor_margin_d: 2.0
  surface_margin_d: 2.0
  contact_separation: 1.005
  critical_separations: [1.005]

figures:
  wanted: [fig_force_ratio]   # and the report's force-ratio section (results/force_ratio/collapse.md)
  force_ratio_statistic: mean

reference:
  checks: []
