d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.58786674187158e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1550
    list_builds_unit: '1'
    particle_steps_per_s: 4524392.809829447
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
    wall_time_s: 72.755284554
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.864352565200757e-14
    last_window_displacement_d_unit: '1'
    list_builds: 1549
    list_builds_unit: '1'
    particle_steps_per_s: 4252349.155896847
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
    wall_time_s: 82.939012843
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~10/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~10/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.65807383534399
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.401977883299443e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.4087415087535832e-12
    final_speed_ratio_unit: '1'
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.366313542427453e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1565
    list_builds_unit: '1'
    particle_steps_per_s: 4052039.2041627723
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144409799325662
    simulated_time_s_unit: s
    state_hash: 2f41288c51388fd2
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
    wall_time_s: 87.038971551
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
    \ 5.048187773461523e-05\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.682707842995128e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1694
    list_builds_unit: '1'
    particle_steps_per_s: 5211465.673455346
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
    wall_time_s: 32.815344307
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.328163874172918e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1650
    list_builds_unit: '1'
    particle_steps_per_s: 5232613.566459785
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
    wall_time_s: 32.682711925
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
d_um~100/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~100/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.474505765546945
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.215877999181564e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.960398557268551e-05
    final_speed_ratio_unit: '1'
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.781000153084953e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1677
    list_builds_unit: '1'
    particle_steps_per_s: 5358119.750288177
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07023763316800338
    simulated_time_s_unit: s
    state_hash: 599caaf87a58b86b
    steps: 159742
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
    wall_time_s: 30.529524685
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
    \ 0.00015963771420352522\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.956659819585999e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 12414826.198249198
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
    wall_time_s: 45.456887607
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.741302761024893e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 12292443.671984734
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
    wall_time_s: 44.379138603
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~1000/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~1000/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.5267220029922758e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011878232944323432
    final_speed_ratio_unit: '1'
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00018847875527316053
    last_window_displacement_d_unit: '1'
    list_builds: 1888
    list_builds_unit: '1'
    particle_steps_per_s: 12291898.470147725
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3028929887596594
    simulated_time_s_unit: s
    state_hash: 145114a56a9adf85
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
    wall_time_s: 45.911429565
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
    \ 0.0005048187773461523\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.676385855435957e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1383
    list_builds_unit: '1'
    particle_steps_per_s: 4712061.515361282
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
    wall_time_s: 145.022100387
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~2/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~2/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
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
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7558978838867294e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1412
    list_builds_unit: '1'
    particle_steps_per_s: 4473508.996885858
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
    wall_time_s: 152.755469284
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
d_um~2/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/sensitivity_confirm/runs/variant~baseline/d_um~2/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 24
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.200766788195928
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.6626662359848953e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.356614699056519e-07
    final_speed_ratio_unit: '1'
    git_revision: f60006a3450d
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.5064073408411892e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1381
    list_builds_unit: '1'
    particle_steps_per_s: 3163120.413922265
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: c77b76a022e24f1a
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
    wall_time_s: 216.040989348
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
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
    \ 2.2576182049286543e-05\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
