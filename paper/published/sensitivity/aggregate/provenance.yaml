d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_mean_sweeps: 3.7928483880296917
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 1.1841169675882254e-13
    final_speed_ratio: 7.002905759895621e-07
    git_revision: 783ea4ac9de3-dirty
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.764018587607411e-07
    list_builds: 1664
    particle_steps_per_s: 1911176.7071755833
    simulated_time_s: 0.07981878994297413
    state_hash: 97044aabdf18cb16
    steps: 363065
    stop_reason: settled
    threads: 1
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    version: 0.1.0
    wall_time_s: 194.529903536
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.448072329071987e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0007981885710176261\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_mean_sweeps: 3.807483508462672
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 1.6499379500854108e-12
    final_speed_ratio: 2.600205063107732e-06
    git_revision: 783ea4ac9de3-dirty
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.8720865729958675e-06
    list_builds: 1674
    particle_steps_per_s: 1923259.1172615706
    simulated_time_s: 0.07981878994297413
    state_hash: a5b8c8f09a74e9a1
    steps: 363065
    stop_reason: settled
    threads: 1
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    version: 0.1.0
    wall_time_s: 193.308265276
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.448072329071987e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0007981885710176261\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~100/seed~3:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~100/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_mean_sweeps: 3.8193977465664353
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 1.1940141194395733e-16
    final_speed_ratio: 2.2424134518067915e-08
    git_revision: 783ea4ac9de3-dirty
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.269218649987794e-08
    list_builds: 1688
    particle_steps_per_s: 1999894.4263042593
    simulated_time_s: 0.11174630592016378
    state_hash: 9d25ac90d203fd7f
    steps: 508291
    stop_reason: settled
    threads: 1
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    version: 0.1.0
    wall_time_s: 260.260540516
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.448072329071987e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0007981885710176261\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_mean_sweeps: 4.988444944692173
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 1.4775709396436457e-27
    final_speed_ratio: 5.6019919864934586e-14
    git_revision: 783ea4ac9de3
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.900543753532138e-11
    list_builds: 1582
    particle_steps_per_s: 1005822.4465672768
    simulated_time_s: 0.028556775704759844
    state_hash: 76b74422869923c6
    steps: 649456
    stop_reason: settled
    threads: 1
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    version: 0.1.0
    wall_time_s: 661.194580301
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\nforces:\n  gravity: true\n  gravity_m_s2: 9.81\n \
    \ particle:\n    normal: true\n    tangential: true\n    rolling: true\n    van_der_waals:\
    \ true\n  floor:\n    normal: true\n    tangential: true\n    rolling: true\n\
    \    van_der_waals: true\n  dashpot_tension: allow\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.397030084372127e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.007139215614635323\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00035696078073176615\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_mean_sweeps: 5.002356587667217
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 6.477086504492761e-27
    final_speed_ratio: 1.1808932743881558e-13
    git_revision: 783ea4ac9de3-dirty
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.284483346386982e-13
    list_builds: 1559
    particle_steps_per_s: 3611094.160682911
    simulated_time_s: 0.028556775704759844
    state_hash: eed018ddb300a211
    steps: 649456
    stop_reason: settled
    threads: 1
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    version: 0.1.0
    wall_time_s: 184.167502661
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.397030084372127e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.007139215614635323\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00035696078073176615\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~20/seed~3:
  provenance:
    build_type: Release
    command_line: results/.tools/packsim run scenes/paper.yaml -o results/sensitivity/runs/variant~baseline/d_um~20/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_mean_sweeps: 5.09787653051169
    dashpot_sweep_cap_hits: 0
    final_kinetic_energy_per_particle_mgd: 1.6035725895114578e-28
    final_speed_ratio: 2.9422102637204803e-14
    git_revision: 783ea4ac9de3-dirty
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.232419476939168e-13
    list_builds: 1583
    particle_steps_per_s: 3809760.2439136473
    simulated_time_s: 0.028556775704759844
    state_hash: d9acebd0c1137b93
    steps: 649456
    stop_reason: settled
    threads: 1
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    version: 0.1.0
    wall_time_s: 174.563787496
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.397030084372127e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.007139215614635323\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00035696078073176615\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
