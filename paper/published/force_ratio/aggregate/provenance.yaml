material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.8841951318501
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.635850455707991e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.620597885486081e-11
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.84784658645542e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1521
    list_builds_unit: '1'
    particle_steps_per_s: 3515577.181061885
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134758670848494
    simulated_time_s_unit: s
    state_hash: fef9fb5406427f35
    steps: 571634
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13339532271820903

      impact_overlap_m: 6.931507004804747e-08

      vdw_overlap_m: 3.8106442958669606e-08

      design_overlap_m: 6.931507004804747e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.00014319498308e-10

      dashpot_binds: false

      normal_elastic_s: 3.794778474161488e-07

      tangential_elastic_s: 2.2259032788698194e-07

      vdw_well_s: 6.181734584912939e-08

      automatic_s: 2.472693833965176e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.472693833965176e-08

      '
    time_step_s: 2.472693833965176e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 166.503781326
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-19\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 1.8367192332617255e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.472693833965176e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.904363631274557
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.8914044269879278e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.407922206449078e-10
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.481904357072516e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1514
    list_builds_unit: '1'
    particle_steps_per_s: 6935879.143288413
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134758670848494
    simulated_time_s_unit: s
    state_hash: 5000440acab5436f
    steps: 571634
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13339532271820903

      impact_overlap_m: 6.931507004804747e-08

      vdw_overlap_m: 3.8106442958669606e-08

      design_overlap_m: 6.931507004804747e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.00014319498308e-10

      dashpot_binds: false

      normal_elastic_s: 3.794778474161488e-07

      tangential_elastic_s: 2.2259032788698194e-07

      vdw_well_s: 6.181734584912939e-08

      automatic_s: 2.472693833965176e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.472693833965176e-08

      '
    time_step_s: 2.472693833965176e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 84.395924393
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-19\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 1.8367192332617255e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.472693833965176e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.039715790288856
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.209422783495848e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.064456259678333e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4093161486951984e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1635
    list_builds_unit: '1'
    particle_steps_per_s: 1161096.3726047499
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06385691717356032
    simulated_time_s_unit: s
    state_hash: a5034b6986bb069b
    steps: 258260
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41872260499041425

      impact_overlap_m: 1.7308375581545239e-06

      vdw_overlap_m: 8.211754752231734e-08

      design_overlap_m: 1.7308375581545239e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797058541859032e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187647308893875e-06

      tangential_elastic_s: 1.770716883311093e-06

      vdw_well_s: 6.181456397967195e-07

      automatic_s: 2.4725825591868783e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.4725825591868783e-07

      '
    time_step_s: 2.4725825591868783e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 227.766874776
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-19\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 2.569318891986167e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.4725825591868783e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-19/material.density_kg_m3~2500/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.178719120266398
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6153724362647755e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.937795925084336e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.818597955575602e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1619
    list_builds_unit: '1'
    particle_steps_per_s: 2747313.608696772
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06385691717356032
    simulated_time_s_unit: s
    state_hash: 063259076327351f
    steps: 258260
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41872260499041425

      impact_overlap_m: 1.7308375581545239e-06

      vdw_overlap_m: 8.211754752231734e-08

      design_overlap_m: 1.7308375581545239e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797058541859032e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187647308893875e-06

      tangential_elastic_s: 1.770716883311093e-06

      vdw_well_s: 6.181456397967195e-07

      automatic_s: 2.4725825591868783e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.4725825591868783e-07

      '
    time_step_s: 2.4725825591868783e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 96.26158299
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-19\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 2.569318891986167e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.4725825591868783e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 18
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 10.282815888320942
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.344518805858237e-28
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.442880286327795e-13
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.810521383276198e-13
    last_window_displacement_d_unit: '1'
    list_builds: 1586
    list_builds_unit: '1'
    particle_steps_per_s: 1273788.849305187
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.016154140130891215
    simulated_time_s_unit: s
    state_hash: 996c025d9d3fa05a
    steps: 206592
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13250951462196225

      impact_overlap_m: 6.894659697062697e-08

      vdw_overlap_m: 8.209784262387902e-09

      design_overlap_m: 6.894659697062697e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.016155190218432e-10

      dashpot_binds: false

      normal_elastic_s: 3.799838477688787e-07

      tangential_elastic_s: 2.228871325231207e-07

      vdw_well_s: 1.954836117914926e-07

      automatic_s: 7.819344471659705e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 7.819344471659705e-08

      '
    time_step_s: 7.819344471659705e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 166.080449691
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-20\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 7.113776240990387e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.819344471659705e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 18
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 10.37849619401664
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2778858473374592e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.0534205748438224e-11
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3904689279037575e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1543
    list_builds_unit: '1'
    particle_steps_per_s: 841954.6560107771
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134872614529816
    simulated_time_s_unit: s
    state_hash: 9d986b70ea8f739a
    steps: 180768
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13250951462196225

      impact_overlap_m: 6.894659697062697e-08

      vdw_overlap_m: 8.209784262387902e-09

      design_overlap_m: 6.894659697062697e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.016155190218432e-10

      dashpot_binds: false

      normal_elastic_s: 3.799838477688787e-07

      tangential_elastic_s: 2.228871325231207e-07

      vdw_well_s: 1.954836117914926e-07

      automatic_s: 7.819344471659705e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 7.819344471659705e-08

      '
    time_step_s: 7.819344471659705e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 219.854157424
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-20\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 7.113776240990387e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.819344471659705e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.942265033103542
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.756958379145193e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.953911113067405e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.079777963612046e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1721
    list_builds_unit: '1'
    particle_steps_per_s: 2614963.5534968893
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.08301698531132674
    simulated_time_s_unit: s
    state_hash: 86cb8079898044cf
    steps: 117208
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41871979237120016

      impact_overlap_m: 1.730828257122892e-06

      vdw_overlap_m: 1.7691689304242225e-08

      design_overlap_m: 1.730828257122892e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.7970687440596297e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187687864000306e-06

      tangential_elastic_s: 1.7707192621520448e-06

      vdw_well_s: 1.95474814747476e-06

      automatic_s: 7.082877048608179e-07

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 7.082877048608179e-07

      '
    time_step_s: 7.082877048608179e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 45.898747859
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-20\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 8.153409293204996e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.082877048608179e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~2.05548e-20/material.density_kg_m3~2500/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=2.05548e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.008010450557034
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4773287880315526e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.016086818514833e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3916269061975206e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1713
    list_builds_unit: '1'
    particle_steps_per_s: 1300852.9089002695
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.08620994628483931
    simulated_time_s_unit: s
    state_hash: 1f3c589713713ebb
    steps: 121716
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41871979237120016

      impact_overlap_m: 1.730828257122892e-06

      vdw_overlap_m: 1.7691689304242225e-08

      design_overlap_m: 1.730828257122892e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.7970687440596297e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187687864000306e-06

      tangential_elastic_s: 1.7707192621520448e-06

      vdw_well_s: 1.95474814747476e-06

      automatic_s: 7.082877048608179e-07

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 7.082877048608179e-07

      '
    time_step_s: 7.082877048608179e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 95.824907007
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 2.05548e-20\n  min_separation_m: 1e-09\n\
    particles:\n  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n\
    \  lognormal:\n    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n\
    \    diameter_ratios: [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters:\
    \ 10.0\n  floor: true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n\
    \  gravity: true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n\
    \    tangential: true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension:\
    \ allow\n  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n\
    \    stiffness_n_m: 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n\
    \  cutoff_gap_m: 8.153409293204996e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.082877048608179e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.389886280913688
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.0261677291252084e-17
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.347310536399827e-08
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3906280701268754e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1459
    list_builds_unit: '1'
    particle_steps_per_s: 3426628.3732795985
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134965983321545
    simulated_time_s_unit: s
    state_hash: 0094b728d0af7ec6
    steps: 1016540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.1354998375837837

      impact_overlap_m: 7.01885393287193e-08

      vdw_overlap_m: 8.20978553812724e-08

      design_overlap_m: 8.20978553812724e-08

      contacts_per_particle: 12.0

      dashpot_s: 5.513273561327361e-10

      dashpot_binds: false

      normal_elastic_s: 3.637561895993753e-07

      tangential_elastic_s: 2.1336847477436825e-07

      vdw_well_s: 3.4762444132354715e-08

      automatic_s: 1.3904977652941886e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3904977652941886e-08

      '
    time_step_s: 1.3904977652941886e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 303.785273764
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-19\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.787443341030788e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.3904977652941886e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.345912113640388
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.7387495288829787e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.9346867799042683e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.428073282440053e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1448
    list_builds_unit: '1'
    particle_steps_per_s: 2026099.6370472691
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134965983321545
    simulated_time_s_unit: s
    state_hash: 770b9bec2111a4ed
    steps: 1016540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.1354998375837837

      impact_overlap_m: 7.01885393287193e-08

      vdw_overlap_m: 8.20978553812724e-08

      design_overlap_m: 8.20978553812724e-08

      contacts_per_particle: 12.0

      dashpot_s: 5.513273561327361e-10

      dashpot_binds: false

      normal_elastic_s: 3.637561895993753e-07

      tangential_elastic_s: 2.1336847477436825e-07

      vdw_well_s: 3.4762444132354715e-08

      automatic_s: 1.3904977652941886e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3904977652941886e-08

      '
    time_step_s: 1.3904977652941886e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 513.765029453
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-19\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.787443341030788e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.3904977652941886e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.76155305504747
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.867380066092383e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.147166015380626e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.820275593302e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1594
    list_builds_unit: '1'
    particle_steps_per_s: 1953222.9344404011
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.05108347656828313
    simulated_time_s_unit: s
    state_hash: 47808b173be5d53f
    steps: 367392
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187293623196012

      impact_overlap_m: 1.7308599038700607e-06

      vdw_overlap_m: 1.7691692053398997e-07

      design_overlap_m: 1.7308599038700607e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797034031422423e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187549876420604e-06

      tangential_elastic_s: 1.7707111682143304e-06

      vdw_well_s: 3.4760879774384803e-07

      automatic_s: 1.3904351909753922e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3904351909753922e-07

      '
    time_step_s: 1.3904351909753922e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 192.610472195
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-19\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.5509512209567966e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.3904351909753922e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-19/material.density_kg_m3~2500/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-19 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.8454008252765437
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.1445106870576345e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.056300287428724e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.21443835207478e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1585
    list_builds_unit: '1'
    particle_steps_per_s: 2618233.2647772585
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.05108347656828313
    simulated_time_s_unit: s
    state_hash: 3b0ee592fb4d273e
    steps: 367392
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187293623196012

      impact_overlap_m: 1.7308599038700607e-06

      vdw_overlap_m: 1.7691692053398997e-07

      design_overlap_m: 1.7308599038700607e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797034031422423e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187549876420604e-06

      tangential_elastic_s: 1.7707111682143304e-06

      vdw_well_s: 3.4760879774384803e-07

      automatic_s: 1.3904351909753922e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3904351909753922e-07

      '
    time_step_s: 1.3904351909753922e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 143.689180543
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-19\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.5509512209567966e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.3904351909753922e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=10000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.6580640478471675
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.5812510310854888e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.509856725076052e-10
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.0211558667280758e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1572
    list_builds_unit: '1'
    particle_steps_per_s: 1266441.7527904361
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015145069370328638
    simulated_time_s_unit: s
    state_hash: 2519c5825bce8c58
    steps: 172215
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13248883131704292

      impact_overlap_m: 1.2002800749332045e-07

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 1.2002800749332045e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.8238710976717064e-09

      dashpot_binds: false

      normal_elastic_s: 6.616109607928284e-07

      tangential_elastic_s: 3.880811533512187e-07

      vdw_well_s: 2.1985700099190891e-07

      automatic_s: 8.794280039676357e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794280039676357e-08

      '
    time_step_s: 8.794280039676357e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 139.247880169
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 10000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.409800080060084e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.794280039676357e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=10000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.7733269459687016
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.817224339475849e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.862061500846903e-10
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.43003525614016e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1559
    list_builds_unit: '1'
    particle_steps_per_s: 2427926.621713938
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015145069370328638
    simulated_time_s_unit: s
    state_hash: b5f7695d2a53effa
    steps: 172215
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13248883131704292

      impact_overlap_m: 1.2002800749332045e-07

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 1.2002800749332045e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.8238710976717064e-09

      dashpot_binds: false

      normal_elastic_s: 6.616109607928284e-07

      tangential_elastic_s: 3.880811533512187e-07

      vdw_well_s: 2.1985700099190891e-07

      automatic_s: 8.794280039676357e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794280039676357e-08

      '
    time_step_s: 8.794280039676357e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 72.634193964
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 10000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.409800080060084e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.794280039676357e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=10000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.127135895010357
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.801223329157829e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00010996538931696084
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2980277760475967e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1724
    list_builds_unit: '1'
    particle_steps_per_s: 4794534.403890572
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07344036582438515
    simulated_time_s_unit: s
    state_hash: cde2e11bdab7a3f7
    steps: 83513
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187197269212009

      impact_overlap_m: 3.013546651576857e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 3.013546651576857e-06

      contacts_per_particle: 12.0

      dashpot_s: 1.1510560718785351e-07

      dashpot_binds: false

      normal_elastic_s: 5.255981899234894e-06

      tangential_elastic_s: 3.0830013985921812e-06

      vdw_well_s: 2.198471071102258e-06

      automatic_s: 8.793884284409033e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793884284409033e-07

      '
    time_step_s: 8.793884284409033e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 17.837391184
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 10000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 7.250828670796158e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.793884284409033e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~10000/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=10000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.194691015401563
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.869526976788853e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011136005652897347
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.340520520774878e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1734
    list_builds_unit: '1'
    particle_steps_per_s: 943570.1845623147
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.08301954397539191
    simulated_time_s_unit: s
    state_hash: 10c7a2b41e47e481
    steps: 94406
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187197269212009

      impact_overlap_m: 3.013546651576857e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 3.013546651576857e-06

      contacts_per_particle: 12.0

      dashpot_s: 1.1510560718785351e-07

      dashpot_binds: false

      normal_elastic_s: 5.255981899234894e-06

      tangential_elastic_s: 3.0830013985921812e-06

      vdw_well_s: 2.198471071102258e-06

      automatic_s: 8.793884284409033e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793884284409033e-07

      '
    time_step_s: 8.793884284409033e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 102.470279632
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 10000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 7.250828670796158e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.793884284409033e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=1250 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 16
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.705991755534438
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2535032278114823e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.6442924285239217e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.1267426516646777e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1540
    list_builds_unit: '1'
    particle_steps_per_s: 2280099.265157809
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134887992335836
    simulated_time_s_unit: s
    state_hash: f56ef86a92f455a6
    steps: 454608
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13303428664058556

      impact_overlap_m: 5.241722853610751e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 5.241722853610751e-08

      contacts_per_particle: 12.0

      dashpot_s: 3.4499152410302363e-10

      dashpot_binds: false

      normal_elastic_s: 2.8774635668366976e-07

      tangential_elastic_s: 1.6878338569329843e-07

      vdw_well_s: 7.773118814635815e-08

      automatic_s: 3.109247525854326e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.109247525854326e-08

      '
    time_step_s: 3.109247525854326e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 204.171027486
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 1250.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.5386539324324628e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.109247525854326e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=1250 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 17
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.576518671030867
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.719045697217895e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.6204879239291738e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.7150510298911677e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1523
    list_builds_unit: '1'
    particle_steps_per_s: 2226584.7867822587
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134887992335836
    simulated_time_s_unit: s
    state_hash: cb420bf703e5466e
    steps: 454608
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13303428664058556

      impact_overlap_m: 5.241722853610751e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 5.241722853610751e-08

      contacts_per_particle: 12.0

      dashpot_s: 3.4499152410302363e-10

      dashpot_binds: false

      normal_elastic_s: 2.8774635668366976e-07

      tangential_elastic_s: 1.6878338569329843e-07

      vdw_well_s: 7.773118814635815e-08

      automatic_s: 3.109247525854326e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.109247525854326e-08

      '
    time_step_s: 3.109247525854326e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 209.076068259
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 1250.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.5386539324324628e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.109247525854326e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=1250 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.766595254325316
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.640228539842204e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.8821856751739594e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.00017281214783927007
    last_window_displacement_d_unit: '1'
    list_builds: 1667
    list_builds_unit: '1'
    particle_steps_per_s: 2850984.8329841625
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.05746936679673503
    simulated_time_s_unit: s
    state_hash: 09d979e7718d524e
    steps: 184842
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187214563680099

      impact_overlap_m: 1.311726701790272e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 1.311726701790272e-06

      contacts_per_particle: 12.0

      dashpot_s: 2.1808398433880226e-08

      dashpot_binds: false

      normal_elastic_s: 2.287797111662495e-06

      tangential_elastic_s: 1.3419531935559672e-06

      vdw_well_s: 7.772769013094295e-07

      automatic_s: 3.1091076052377185e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.1091076052377185e-07

      '
    time_step_s: 3.1091076052377185e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 66.391380426
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 1250.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.0454420299045746e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.1091076052377185e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~1250/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=1250 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.754985623568123
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2262811399406734e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.494136709896038e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.4701501575875105e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1624
    list_builds_unit: '1'
    particle_steps_per_s: 2427697.5809006644
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06066210939655365
    simulated_time_s_unit: s
    state_hash: 73387ef2ad44c729
    steps: 195111
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187214563680099

      impact_overlap_m: 1.311726701790272e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 1.311726701790272e-06

      contacts_per_particle: 12.0

      dashpot_s: 2.1808398433880226e-08

      dashpot_binds: false

      normal_elastic_s: 2.287797111662495e-06

      tangential_elastic_s: 1.3419531935559672e-06

      vdw_well_s: 7.772769013094295e-07

      automatic_s: 3.1091076052377185e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.1091076052377185e-07

      '
    time_step_s: 3.1091076052377185e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 82.302617107
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 1250.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.0454420299045746e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.1091076052377185e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 23
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.1635946420123915
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.116987949113099e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.6415709156460413e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.777198917280082e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1217
    list_builds_unit: '1'
    particle_steps_per_s: 1655913.2491238753
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 2f94007d82c62c9d
    steps: 870924
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.10014647806535158

      impact_overlap_m: 5.510915213698047e-09

      vdw_overlap_m: 8.190115131786694e-09

      design_overlap_m: 8.190115131786694e-09

      contacts_per_particle: 12.0

      dashpot_s: 5.5198902749985286e-12

      dashpot_binds: false

      normal_elastic_s: 3.6397440377032655e-08

      tangential_elastic_s: 2.1349647266460702e-08

      vdw_well_s: 1.0997800660583886e-08

      automatic_s: 4.3991202642335546e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3991202642335546e-09

      '
    time_step_s: 4.3991202642335546e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 538.585299563
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.728479827375077e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3991202642335546e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 1.5963771420352523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.613482921586729
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.990416700150315e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.5400310243997035e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3415073308933684e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1275
    list_builds_unit: '1'
    particle_steps_per_s: 1712323.1356058621
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: d41086b86de0caef
    steps: 870924
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.10014647806535158

      impact_overlap_m: 5.510915213698047e-09

      vdw_overlap_m: 8.190115131786694e-09

      design_overlap_m: 8.190115131786694e-09

      contacts_per_particle: 12.0

      dashpot_s: 5.5198902749985286e-12

      dashpot_binds: false

      normal_elastic_s: 3.6397440377032655e-08

      tangential_elastic_s: 2.1349647266460702e-08

      vdw_well_s: 1.0997800660583886e-08

      automatic_s: 4.3991202642335546e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3991202642335546e-09

      '
    time_step_s: 4.3991202642335546e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 520.843259058
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.728479827375077e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3991202642335546e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 1.5963771420352523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.469942822301169
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.719081258885365e-24
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.891838144281562e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.58786674187158e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1550
    list_builds_unit: '1'
    particle_steps_per_s: 1591732.8069018563
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 059162fe4851786c
    steps: 321454
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13272287237534341

      impact_overlap_m: 6.90353931543492e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 6.90353931543492e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.012284831196765e-10

      dashpot_binds: false

      normal_elastic_s: 3.798616010453312e-07

      tangential_elastic_s: 2.2281542626025758e-07

      vdw_well_s: 1.0992850049595446e-07

      automatic_s: 4.3971400198381786e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3971400198381786e-08

      '
    time_step_s: 4.3971400198381786e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 206.800048253
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.1635504027350175e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3971400198381786e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.427042956897928
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.203699176133188e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.7369439114171932e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.864352565200757e-14
    last_window_displacement_d_unit: '1'
    list_builds: 1549
    list_builds_unit: '1'
    particle_steps_per_s: 2571348.676331801
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144409799325662
    simulated_time_s_unit: s
    state_hash: 3a344c54cdbd941c
    steps: 344415
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13272287237534341

      impact_overlap_m: 6.90353931543492e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 6.90353931543492e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.012284831196765e-10

      dashpot_binds: false

      normal_elastic_s: 3.798616010453312e-07

      tangential_elastic_s: 2.2281542626025758e-07

      vdw_well_s: 1.0992850049595446e-07

      automatic_s: 4.3971400198381786e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3971400198381786e-08

      '
    time_step_s: 4.3971400198381786e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 137.158926445
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.1635504027350175e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3971400198381786e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.512900965850913
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.3114043651143978e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.296529383223059e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.682707842995128e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1694
    list_builds_unit: '1'
    particle_steps_per_s: 2551934.8196013635
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07343025285745808
    simulated_time_s_unit: s
    state_hash: 0ef6cb076b48acf4
    steps: 167003
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187204681135651

      impact_overlap_m: 1.7308304917319309e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 1.7308304917319309e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797066292933735e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187678120453327e-06

      tangential_elastic_s: 1.770718690624792e-06

      vdw_well_s: 1.099235535551129e-06

      automatic_s: 4.3969421422045163e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969421422045163e-07

      '
    time_step_s: 4.3969421422045163e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 67.013268606
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.448072329071987e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3969421422045163e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.560181553624785
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.069920517347412e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.134499777048423e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.328163874172918e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1650
    list_builds_unit: '1'
    particle_steps_per_s: 1269216.1533138158
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07343025285745808
    simulated_time_s_unit: s
    state_hash: 36657ffcb32994d6
    steps: 167003
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187204681135651

      impact_overlap_m: 1.7308304917319309e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 1.7308304917319309e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797066292933735e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187678120453327e-06

      tangential_elastic_s: 1.770718690624792e-06

      vdw_well_s: 1.099235535551129e-06

      automatic_s: 4.3969421422045163e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969421422045163e-07

      '
    time_step_s: 4.3969421422045163e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 134.750792962
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.448072329071987e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.3969421422045163e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set material.hamaker_j=6.5e-20
      --set material.density_kg_m3=2500 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.355378566226915e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00021061669774811702
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.956659819585999e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 2748653.053772913
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3028929887596594
    simulated_time_s_unit: s
    state_hash: 724ea3bee0236415
    steps: 551100
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.3241072601535901

      impact_overlap_m: 4.347641426633847e-05

      vdw_overlap_m: 8.211953111838481e-08

      design_overlap_m: 4.347641426633847e-05

      contacts_per_particle: 12.0

      dashpot_s: 2.395789124544471e-06

      dashpot_binds: true

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 5.496152944287052e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.496152944287052e-07

      '
    time_step_s: 5.496152944287052e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 205.311228652
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.4522273929721141e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 5.496152944287052e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set material.hamaker_j=6.5e-20
      --set material.density_kg_m3=2500 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.237547326441799e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00019007923340320503
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.741302761024893e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 3807282.599422521
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.2927965558010041
    simulated_time_s_unit: s
    state_hash: a51e5a225f953470
    steps: 532730
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.3241072601535901

      impact_overlap_m: 4.347641426633847e-05

      vdw_overlap_m: 8.211953111838481e-08

      design_overlap_m: 4.347641426633847e-05

      contacts_per_particle: 12.0

      dashpot_s: 2.395789124544471e-06

      dashpot_binds: true

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 5.496152944287052e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.496152944287052e-07

      '
    time_step_s: 5.496152944287052e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 143.283156879
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.4522273929721141e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 5.496152944287052e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 23
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.247470887673098
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.194288048277463e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.9107425095553996e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.676385855435957e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1383
    list_builds_unit: '1'
    particle_steps_per_s: 2504980.553531934
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 40003b250f361094
    steps: 667329
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.07466950057704565

      impact_overlap_m: 8.714847217198145e-09

      vdw_overlap_m: 1.0332657128752547e-08

      design_overlap_m: 1.0332657128752547e-08

      contacts_per_particle: 12.0

      dashpot_s: 2.7799976467347045e-11

      dashpot_binds: false

      normal_elastic_s: 8.168227685467204e-08

      tangential_elastic_s: 4.791237462591066e-08

      vdw_well_s: 2.199009899890446e-08

      automatic_s: 8.796039599561785e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.796039599561785e-09

      '
    time_step_s: 8.796039599561785e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 272.803410704
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.8544026031059405e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.796039599561785e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.2576182049286543e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~2/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~2/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 22
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.965304220257175
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.8689689440996499e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.498052125070609e-07
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7558978838867294e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1412
    list_builds_unit: '1'
    particle_steps_per_s: 1144496.7078333881
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: c8e3a2e811ee8f90
    steps: 667329
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.07466950057704565

      impact_overlap_m: 8.714847217198145e-09

      vdw_overlap_m: 1.0332657128752547e-08

      design_overlap_m: 1.0332657128752547e-08

      contacts_per_particle: 12.0

      dashpot_s: 2.7799976467347045e-11

      dashpot_binds: false

      normal_elastic_s: 8.168227685467204e-08

      tangential_elastic_s: 4.791237462591066e-08

      vdw_well_s: 2.199009899890446e-08

      automatic_s: 8.796039599561785e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.796039599561785e-09

      '
    time_step_s: 8.796039599561785e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 597.085136138
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.8544026031059405e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.796039599561785e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.2576182049286543e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.099905559661657
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.208713020675515e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.620085620768593e-11
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.935262728460712e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1572
    list_builds_unit: '1'
    particle_steps_per_s: 847908.6105473976
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: bccc195e82cf915a
    steps: 243540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.1873122812442093

      impact_overlap_m: 1.8188554384320478e-07

      vdw_overlap_m: 2.228775780111643e-08

      design_overlap_m: 1.8188554384320478e-07

      contacts_per_particle: 12.0

      dashpot_s: 2.0953247647404537e-09

      dashpot_binds: false

      normal_elastic_s: 7.091388746484773e-07

      tangential_elastic_s: 4.1595960264923933e-07

      vdw_well_s: 2.1985150421860634e-07

      automatic_s: 8.794060168744254e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794060168744254e-08

      '
    time_step_s: 8.794060168744254e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 294.118706759
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.794060168744254e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0014278431229270646\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 7.139215614635324e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.112361419068736
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1268829454524002e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.156746837738011e-11
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.226244135043488e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1555
    list_builds_unit: '1'
    particle_steps_per_s: 2786944.260084215
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: ad13657c75b6c607
    steps: 243540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.1873122812442093

      impact_overlap_m: 1.8188554384320478e-07

      vdw_overlap_m: 2.228775780111643e-08

      design_overlap_m: 1.8188554384320478e-07

      contacts_per_particle: 12.0

      dashpot_s: 2.0953247647404537e-09

      dashpot_binds: false

      normal_elastic_s: 7.091388746484773e-07

      tangential_elastic_s: 4.1595960264923933e-07

      vdw_well_s: 2.1985150421860634e-07

      automatic_s: 8.794060168744254e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794060168744254e-08

      '
    time_step_s: 8.794060168744254e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 89.484453015
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.794060168744254e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0014278431229270646\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 7.139215614635324e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~200/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~200/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set material.hamaker_j=6.5e-20
      --set material.density_kg_m3=2500 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.931013759311044e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011177790744786677
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 3.476166965400145e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1763
    list_builds_unit: '1'
    particle_steps_per_s: 4990932.919504713
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12642584072285312
    simulated_time_s_unit: s
    state_hash: 1df8ba67097c56ea
    steps: 1150128
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.592158941944225

      impact_overlap_m: 4.567681505687734e-06

      vdw_overlap_m: 4.802328087905942e-08

      design_overlap_m: 4.567681505687734e-06

      contacts_per_particle: 12.0

      dashpot_s: 1.3222163723102332e-07

      dashpot_binds: true

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 1.099232787331959e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.099232787331959e-07

      '
    time_step_s: 1.099232787331959e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 235.979185728
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0002\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 7.256081716311028e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.099232787331959e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00022576182049286546\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~200/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~200/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set material.hamaker_j=6.5e-20
      --set material.density_kg_m3=2500 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.213539893686999e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.669429281749074e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 1.0064614895307462e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1784
    list_builds_unit: '1'
    particle_steps_per_s: 5593560.007500444
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12191063212560838
    simulated_time_s_unit: s
    state_hash: 466eafcdef63b6a1
    steps: 1109052
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.592158941944225

      impact_overlap_m: 4.567681505687734e-06

      vdw_overlap_m: 4.802328087905942e-08

      design_overlap_m: 4.567681505687734e-06

      contacts_per_particle: 12.0

      dashpot_s: 1.3222163723102332e-07

      dashpot_binds: true

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 1.099232787331959e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.099232787331959e-07

      '
    time_step_s: 1.099232787331959e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 203.044637278
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0002\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 7.256081716311028e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.099232787331959e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00022576182049286546\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.308735536099256
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.294997162119659e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.3483711369593796e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.936958647123427e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1509
    list_builds_unit: '1'
    particle_steps_per_s: 1902915.1964755566
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 3fe05244538a0686
    steps: 454580
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.0953799896320402

      impact_overlap_m: 2.6500313144943864e-08

      vdw_overlap_m: 1.4034793178276146e-08

      design_overlap_m: 2.6500313144943864e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.7154377233063364e-10

      dashpot_binds: false

      normal_elastic_s: 2.029051634615346e-07

      tangential_elastic_s: 1.1901808543605291e-07

      vdw_well_s: 5.49669989405194e-08

      automatic_s: 2.1986799576207764e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1986799576207764e-08

      '
    time_step_s: 2.1986799576207764e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 244.624509324
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.6337207544822584e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1986799576207764e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 3.569607807317662e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.310741783624444
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.039770252181868e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.5777418698440606e-09
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.1662875437284405e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1499
    list_builds_unit: '1'
    particle_steps_per_s: 3618671.6932155434
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 9fe140a2ab5fa258
    steps: 454580
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.0953799896320402

      impact_overlap_m: 2.6500313144943864e-08

      vdw_overlap_m: 1.4034793178276146e-08

      design_overlap_m: 2.6500313144943864e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.7154377233063364e-10

      dashpot_binds: false

      normal_elastic_s: 2.029051634615346e-07

      tangential_elastic_s: 1.1901808543605291e-07

      vdw_well_s: 5.49669989405194e-08

      automatic_s: 2.1986799576207764e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1986799576207764e-08

      '
    time_step_s: 2.1986799576207764e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 128.636717937
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.6337207544822584e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1986799576207764e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 3.569607807317662e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~50/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~50/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.459341093018845
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.04495781969423e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.6209982835009114e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4828010710257328e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1625
    list_builds_unit: '1'
    particle_steps_per_s: 2486556.115714125
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.04289480339252774
    simulated_time_s_unit: s
    state_hash: 658b000c8afa1081
    steps: 195111
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2960849740000087

      impact_overlap_m: 6.558707809831606e-07

      vdw_overlap_m: 3.0251561158857927e-08

      design_overlap_m: 6.558707809831606e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.0904137452190233e-08

      dashpot_binds: false

      normal_elastic_s: 1.6177122700052864e-06

      tangential_elastic_s: 9.489015157514222e-07

      vdw_well_s: 5.496205159182176e-07

      automatic_s: 2.1984820636728704e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984820636728704e-07

      '
    time_step_s: 2.1984820636728704e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 80.358491582
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.871451599046924e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984820636728704e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0022576182049286546\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00011288091024643273\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~50/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~2500/d_um~50/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.365374549615347
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4572202287936676e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.3628837932894234e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.308886476349491e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1599
    list_builds_unit: '1'
    particle_steps_per_s: 2147118.723988639
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.03612193969897073
    simulated_time_s_unit: s
    state_hash: 0ee45902b9afc627
    steps: 164304
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2960849740000087

      impact_overlap_m: 6.558707809831606e-07

      vdw_overlap_m: 3.0251561158857927e-08

      design_overlap_m: 6.558707809831606e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.0904137452190233e-08

      dashpot_binds: false

      normal_elastic_s: 1.6177122700052864e-06

      tangential_elastic_s: 9.489015157514222e-07

      vdw_well_s: 5.496205159182176e-07

      automatic_s: 2.1984820636728704e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984820636728704e-07

      '
    time_step_s: 2.1984820636728704e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 78.36048549
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.871451599046924e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984820636728704e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0022576182049286546\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00011288091024643273\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=5000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 14
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.196795187648846
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.349998583898619e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.794510562422798e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3284038825303775e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1576
    list_builds_unit: '1'
    particle_steps_per_s: 2974152.3483426664
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144522848931252
    simulated_time_s_unit: s
    state_hash: fcad45953e7beb92
    steps: 243540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13256689091307

      impact_overlap_m: 9.100709251971539e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 9.100709251971539e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.0472920915502647e-09

      dashpot_binds: false

      normal_elastic_s: 5.013482841020437e-07

      tangential_elastic_s: 2.9407587215880444e-07

      vdw_well_s: 1.554623762927163e-07

      automatic_s: 6.218495051708652e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.218495051708652e-08

      '
    time_step_s: 6.218495051708652e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 83.851709018
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 5000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 8.685805215549302e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.218495051708652e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=5000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 14
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.16113985382278
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.674536716159501e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.420055967711198e-13
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.566158149588521e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1542
    list_builds_unit: '1'
    particle_steps_per_s: 1597253.049440881
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144522848931252
    simulated_time_s_unit: s
    state_hash: 14225435a8cffeb4
    steps: 243540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13256689091307

      impact_overlap_m: 9.100709251971539e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 9.100709251971539e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.0472920915502647e-09

      dashpot_binds: false

      normal_elastic_s: 5.013482841020437e-07

      tangential_elastic_s: 2.9407587215880444e-07

      vdw_well_s: 1.554623762927163e-07

      automatic_s: 6.218495051708652e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.218495051708652e-08

      '
    time_step_s: 6.218495051708652e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 156.141630645
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 5000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 8.685805215549302e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.218495051708652e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=5000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.239235869615617
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.505883143900602e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00015208906946419058
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.776008868071932e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1696
    list_builds_unit: '1'
    particle_steps_per_s: 1707753.8446029925
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06705412372216188
    simulated_time_s_unit: s
    state_hash: 97c4fe12081f6c6c
    steps: 107835
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187199739854681

      impact_overlap_m: 2.283842369932164e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 2.283842369932164e-06

      contacts_per_particle: 12.0

      dashpot_s: 6.611079521042656e-08

      dashpot_binds: false

      normal_elastic_s: 3.983288948909227e-06

      tangential_elastic_s: 2.3364778714842185e-06

      vdw_well_s: 1.554553802618859e-06

      automatic_s: 6.218215210475437e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.218215210475437e-07

      '
    time_step_s: 6.218215210475437e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 64.670728458
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 5000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.0248079891114668e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.218215210475437e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~5000/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=5000 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.321187040807294
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.390594939910451e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00010015385013575605
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.161482990897028e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1699
    list_builds_unit: '1'
    particle_steps_per_s: 1527115.5746269762
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07024717723274101
    simulated_time_s_unit: s
    state_hash: 68f0a6bc21a1fb44
    steps: 112970
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187199739854681

      impact_overlap_m: 2.283842369932164e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 2.283842369932164e-06

      contacts_per_particle: 12.0

      dashpot_s: 6.611079521042656e-08

      dashpot_binds: false

      normal_elastic_s: 3.983288948909227e-06

      tangential_elastic_s: 2.3364778714842185e-06

      vdw_well_s: 1.554553802618859e-06

      automatic_s: 6.218215210475437e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.218215210475437e-07

      '
    time_step_s: 6.218215210475437e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 75.752466845
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 5000.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.0248079891114668e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.218215210475437e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=625 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 18
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.465124870121386
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.3794626741027147e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.3397218309266627e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.859697334877611e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1512
    list_builds_unit: '1'
    particle_steps_per_s: 6028190.6297595445
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: d0c7c10a3d0f6501
    steps: 642908
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13365493841525292

      impact_overlap_m: 3.9873026044664223e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 3.9873026044664223e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.9777703360587506e-10

      dashpot_binds: false

      normal_elastic_s: 2.1786805196129608e-07

      tangential_elastic_s: 1.2779486721653405e-07

      vdw_well_s: 5.496425024797723e-08

      automatic_s: 2.1985700099190893e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1985700099190893e-08

      '
    time_step_s: 2.1985700099190893e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 109.210855973
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 625.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.0064740102044286e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1985700099190893e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=625 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 18
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.536699652205293
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.721161130898962e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.8306095597960485e-12
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.8211097571388632e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1501
    list_builds_unit: '1'
    particle_steps_per_s: 1376057.4612524612
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: ce6a3ed61923ffe7
    steps: 642908
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13365493841525292

      impact_overlap_m: 3.9873026044664223e-08

      vdw_overlap_m: 1.76874467610634e-08

      design_overlap_m: 3.9873026044664223e-08

      contacts_per_particle: 12.0

      dashpot_s: 1.9777703360587506e-10

      dashpot_binds: false

      normal_elastic_s: 2.1786805196129608e-07

      tangential_elastic_s: 1.2779486721653405e-07

      vdw_well_s: 5.496425024797723e-08

      automatic_s: 2.1985700099190893e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1985700099190893e-08

      '
    time_step_s: 2.1985700099190893e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 478.424212216
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 625.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.0064740102044286e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1985700099190893e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=625 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.102084896190072
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.855981269691833e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.182188925947647e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.218266294549389e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1630
    list_builds_unit: '1'
    particle_steps_per_s: 2538667.357857052
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06066395119467438
    simulated_time_s_unit: s
    state_hash: 3732d1288bd468c6
    steps: 275937
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41872343286990205

      impact_overlap_m: 9.941067003092135e-07

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 9.941067003092135e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.2525612053102287e-08

      dashpot_binds: false

      normal_elastic_s: 1.7338243546405008e-06

      tangential_elastic_s: 1.0170093833557475e-06

      vdw_well_s: 5.496177677755645e-07

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 111.30320468
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 625.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.887832885247574e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-20/material.density_kg_m3~625/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-20 --set material.density_kg_m3=625 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.123702250070769
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4630816710019408e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.672182666510619e-06
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.3809390427786434e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1630
    list_builds_unit: '1'
    particle_steps_per_s: 1659485.968596178
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.05747111165811257
    simulated_time_s_unit: s
    state_hash: d15fb1ef740bdb58
    steps: 261414
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.41872343286990205

      impact_overlap_m: 9.941067003092135e-07

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 9.941067003092135e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.2525612053102287e-08

      dashpot_binds: false

      normal_elastic_s: 1.7338243546405008e-06

      tangential_elastic_s: 1.0170093833557475e-06

      vdw_well_s: 5.496177677755645e-07

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 161.308667402
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 625.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.887832885247574e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-21 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 17
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 10.45351276163561
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.212075823410163e-28
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.519544957288851e-13
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.6546001645790108e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1587
    list_builds_unit: '1'
    particle_steps_per_s: 1739804.0760851568
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.016153653474771244
    simulated_time_s_unit: s
    state_hash: 43a977794b62c052
    steps: 181168
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13244197347591394

      impact_overlap_m: 6.891848143737164e-08

      vdw_overlap_m: 3.8106448880127065e-09

      design_overlap_m: 6.891848143737164e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.017382220764102e-10

      dashpot_binds: false

      normal_elastic_s: 3.800225957733809e-07

      tangential_elastic_s: 2.2290986094082898e-07

      vdw_well_s: 3.476244413315108e-07

      automatic_s: 8.91639443763316e-08

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 8.91639443763316e-08

      '
    time_step_s: 8.91639443763316e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 106.631756111
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-21\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.2266532884765933e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.91639443763316e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-21 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 17
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 10.368630221672701
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.586527301319493e-28
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.804666560567958e-13
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.0932221927307964e-13
    last_window_displacement_d_unit: '1'
    list_builds: 1574
    list_builds_unit: '1'
    particle_steps_per_s: 1545305.067402891
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.016153653474771244
    simulated_time_s_unit: s
    state_hash: 39f04ae8a732131e
    steps: 181168
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13244197347591394

      impact_overlap_m: 6.891848143737164e-08

      vdw_overlap_m: 3.8106448880127065e-09

      design_overlap_m: 6.891848143737164e-08

      contacts_per_particle: 12.0

      dashpot_s: 6.017382220764102e-10

      dashpot_binds: false

      normal_elastic_s: 3.800225957733809e-07

      tangential_elastic_s: 2.2290986094082898e-07

      vdw_well_s: 3.476244413315108e-07

      automatic_s: 8.91639443763316e-08

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 8.91639443763316e-08

      '
    time_step_s: 8.91639443763316e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 120.052352557
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-21\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.2266532884765933e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 8.91639443763316e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.048187773461523e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-21 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.784870547597921
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.5842808175274686e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.9384493157612573e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.00016150682471946295
    last_window_displacement_d_unit: '1'
    list_builds: 1747
    list_builds_unit: '1'
    particle_steps_per_s: 3882101.7947875448
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0894029163834952
    simulated_time_s_unit: s
    state_hash: b4dc5f6b056f54ec
    steps: 126224
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187195786825706

      impact_overlap_m: 1.730827550476884e-06

      vdw_overlap_m: 8.21175602827727e-09

      design_overlap_m: 1.730827550476884e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797069519175324e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187690945186215e-06

      tangential_elastic_s: 1.7707194428851724e-06

      vdw_well_s: 3.4760879772728585e-06

      automatic_s: 7.08287777154069e-07

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 7.08287777154069e-07

      '
    time_step_s: 7.08287777154069e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 33.295703653
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-21\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.588268098433047e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.08287777154069e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/force_ratio/runs/material.hamaker_j~6.5e-21/material.density_kg_m3~2500/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set material.hamaker_j=6.5e-21 --set material.density_kg_m3=2500 --threads
      1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.828439096778141
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.188679678533078e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.709723201488067e-05
    final_speed_ratio_unit: '1'
    git_revision: 526684c9d155
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.332105595070274e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1824
    list_builds_unit: '1'
    particle_steps_per_s: 1045782.640488356
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.09259587768290575
    simulated_time_s_unit: s
    state_hash: 7f4dcf0dec6009aa
    steps: 130732
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.4187195786825706

      impact_overlap_m: 1.730827550476884e-06

      vdw_overlap_m: 8.21175602827727e-09

      design_overlap_m: 1.730827550476884e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.797069519175324e-08

      dashpot_binds: false

      normal_elastic_s: 3.0187690945186215e-06

      tangential_elastic_s: 1.7707194428851724e-06

      vdw_well_s: 3.4760879772728585e-06

      automatic_s: 7.08287777154069e-07

      binding: tangential_elastic

      design_contact: pair

      chosen_s: 7.08287777154069e-07

      '
    time_step_s: 7.08287777154069e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 128.010146184
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-21\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.588268098433047e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 7.08287777154069e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00015963771420352522\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
