box.width_diameters~10/particles.count~1024/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.682707842995128e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1694
    list_builds_unit: '1'
    particle_steps_per_s: 6337315.665168451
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
    wall_time_s: 26.98572896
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
box.width_diameters~10/particles.count~1024/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.328163874172918e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1650
    list_builds_unit: '1'
    particle_steps_per_s: 6502272.898418511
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
    wall_time_s: 26.301155761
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
box.width_diameters~10/particles.count~1024/d_um~100/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~100/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.781000153084953e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1677
    list_builds_unit: '1'
    particle_steps_per_s: 6686535.438561674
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
    wall_time_s: 24.464376039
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
    \ 0.00015963771420352522\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~100/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~100/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.442232474865721
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.3657491955482344e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1735054760464127e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.6964391354480173e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1686
    list_builds_unit: '1'
    particle_steps_per_s: 6986680.299772199
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06385239378909399
    simulated_time_s_unit: s
    state_hash: 7a8fc4b58a6d454e
    steps: 145220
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
    wall_time_s: 21.285046124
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
    \ 0.00015963771420352522\nrun:\n  seed: 4\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.956659819585999e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 27958674.84076732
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
    wall_time_s: 20.18526844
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
box.width_diameters~10/particles.count~1024/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.741302761024893e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 27599855.335358165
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
    wall_time_s: 19.76612331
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
box.width_diameters~10/particles.count~1024/d_um~1000/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~1000/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00018847875527316053
    last_window_displacement_d_unit: '1'
    list_builds: 1888
    list_builds_unit: '1'
    particle_steps_per_s: 27543820.923355184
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
    wall_time_s: 20.489296696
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
    \ 0.0005048187773461523\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~1000/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~1000/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=4 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=1024 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.865857202807641e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.287847329839271e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00011338059004008544
    last_window_displacement_d_unit: '1'
    list_builds: 1842
    list_builds_unit: '1'
    particle_steps_per_s: 27596690.676343344
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3028929887596594
    simulated_time_s_unit: s
    state_hash: f8d38a3313e9e389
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
    wall_time_s: 20.450050448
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
    \ 0.0005048187773461523\nrun:\n  seed: 4\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.676385855435957e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1383
    list_builds_unit: '1'
    particle_steps_per_s: 3583697.68815309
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
    wall_time_s: 190.687293769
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
box.width_diameters~10/particles.count~1024/d_um~2/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~2/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7558978838867294e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1412
    list_builds_unit: '1'
    particle_steps_per_s: 4450732.444813673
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
    wall_time_s: 153.541217866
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
box.width_diameters~10/particles.count~1024/d_um~2/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~2/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.5064073408411892e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1381
    list_builds_unit: '1'
    particle_steps_per_s: 5328035.166636833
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
    wall_time_s: 128.256410536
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
    \ 2.2576182049286543e-05\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~2/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~2/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 22
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.061057589285046
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.0812081680962093e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.300097154503737e-06
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.096341910556152e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1390
    list_builds_unit: '1'
    particle_steps_per_s: 3309222.180903249
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 0719200d30657a26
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
    wall_time_s: 206.507198978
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
    \ 2.2576182049286543e-05\nrun:\n  seed: 4\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.935262728460712e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1572
    list_builds_unit: '1'
    particle_steps_per_s: 6807089.369192538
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
    wall_time_s: 36.637001166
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
box.width_diameters~10/particles.count~1024/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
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
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.226244135043488e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1555
    list_builds_unit: '1'
    particle_steps_per_s: 6876105.02835325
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
    wall_time_s: 36.269260792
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
box.width_diameters~10/particles.count~1024/d_um~20/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~20/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.083550956721688
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2381375576831658e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.372347508756081e-11
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.4375150586481526e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1569
    list_builds_unit: '1'
    particle_steps_per_s: 6752027.685857236
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 73e625a67a16af0c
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
    wall_time_s: 36.935737628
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
    \ 7.139215614635324e-05\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~1024/d_um~20/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~1024/d_um~20/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=1024 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.258919222714955
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1494405645951115e-17
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.733524324105346e-09
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.6964519938365175e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1586
    list_builds_unit: '1'
    particle_steps_per_s: 6319792.324639093
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.022844857743957076
    simulated_time_s_unit: s
    state_hash: d8c3f01a82dd7b8d
    steps: 259776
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
    wall_time_s: 42.092641952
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
    \ 7.139215614635324e-05\nrun:\n  seed: 4\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
box.width_diameters~10/particles.count~2048/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.6675771626191676
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.855565457879999e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00015667469911048352
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.083735390347448e-05
    last_window_displacement_d_unit: '1'
    list_builds: 3276
    list_builds_unit: '1'
    particle_steps_per_s: 6310263.310958422
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.08620073161527687
    simulated_time_s_unit: s
    state_hash: f9b3e37ceb3062d3
    steps: 196047
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.5921594660467585

      impact_overlap_m: 2.283842369932164e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 2.283842369932164e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.305539760521328e-08

      dashpot_binds: false

      normal_elastic_s: 2.8166106271991497e-06

      tangential_elastic_s: 1.6521393470188017e-06

      vdw_well_s: 1.099235535551129e-06

      automatic_s: 4.3969421422045163e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969421422045163e-07

      '
    time_step_s: 4.3969421422045163e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 63.6293132
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.688236945536215
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.270469447875854e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.0288415084289062e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3680259305368733e-05
    last_window_displacement_d_unit: '1'
    list_builds: 3273
    list_builds_unit: '1'
    particle_steps_per_s: 6333610.6299415175
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.08300811192582218
    simulated_time_s_unit: s
    state_hash: 86d597f2a8bc18d6
    steps: 188786
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.5921594660467585

      impact_overlap_m: 2.283842369932164e-06

      vdw_overlap_m: 3.811559508520422e-08

      design_overlap_m: 2.283842369932164e-06

      contacts_per_particle: 12.0

      dashpot_s: 3.305539760521328e-08

      dashpot_binds: false

      normal_elastic_s: 2.8166106271991497e-06

      tangential_elastic_s: 1.6521393470188017e-06

      vdw_well_s: 1.099235535551129e-06

      automatic_s: 4.3969421422045163e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969421422045163e-07

      '
    time_step_s: 4.3969421422045163e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 61.04668066
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.7811671570652085e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0005209565682198317
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 2.216544418687161e-05
    last_window_displacement_d_unit: '1'
    list_builds: 3708
    list_builds_unit: '1'
    particle_steps_per_s: 24293318.82967113
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.4240501842635232
    simulated_time_s_unit: s
    state_hash: 4603d7bbdab49d38
    steps: 771540
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.8725704431360752

      impact_overlap_m: 5.736747250231386e-05

      vdw_overlap_m: 8.211953111838481e-08

      design_overlap_m: 5.736747250231386e-05

      contacts_per_particle: 12.0

      dashpot_s: 2.085655572895426e-06

      dashpot_binds: true

      normal_elastic_s: 2.2373138749288227e-05

      tangential_elastic_s: 1.3123412404634295e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 5.496152944287052e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.496152944287052e-07

      '
    time_step_s: 5.496152944287052e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 65.045091311
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=10 --set
      particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.082373590408189e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00042291497882851665
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.0001164989567786673
    last_window_displacement_d_unit: '1'
    list_builds: 3666
    list_builds_unit: '1'
    particle_steps_per_s: 25098605.69790109
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.37356801947024665
    simulated_time_s_unit: s
    state_hash: e03433e6bcd7899b
    steps: 679690
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.8725704431360752

      impact_overlap_m: 5.736747250231386e-05

      vdw_overlap_m: 8.211953111838481e-08

      design_overlap_m: 5.736747250231386e-05

      contacts_per_particle: 12.0

      dashpot_s: 2.085655572895426e-06

      dashpot_binds: true

      normal_elastic_s: 2.2373138749288227e-05

      tangential_elastic_s: 1.3123412404634295e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 5.496152944287052e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.496152944287052e-07

      '
    time_step_s: 5.496152944287052e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 55.463401169
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 27
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.242315426290647
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.051166528454108e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.309194973729795e-06
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.302951426329161e-05
    last_window_displacement_d_unit: '1'
    list_builds: 2859
    list_builds_unit: '1'
    particle_steps_per_s: 2620216.2420457103
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.008127487813757493
    simulated_time_s_unit: s
    state_hash: 491c8ea0e90f7ecd
    steps: 923994
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.09529981307776107

      impact_overlap_m: 1.0592996274327334e-08

      vdw_overlap_m: 1.0332657128752547e-08

      design_overlap_m: 1.0592996274327334e-08

      contacts_per_particle: 12.0

      dashpot_s: 2.7456237802993147e-11

      dashpot_binds: false

      normal_elastic_s: 8.11757172602642e-08

      tangential_elastic_s: 4.7615241955370646e-08

      vdw_well_s: 2.199009899890446e-08

      automatic_s: 8.796039599561785e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.796039599561785e-09

      '
    time_step_s: 8.796039599561785e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 722.215688217
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.385013242177877
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.158929110492684e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.531742658894555e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.1252023000881775e-06
    last_window_displacement_d_unit: '1'
    list_builds: 3128
    list_builds_unit: '1'
    particle_steps_per_s: 6742859.345995472
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.028556072179946344
    simulated_time_s_unit: s
    state_hash: 193f47491713c8c3
    steps: 324720
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2648605128500992

      impact_overlap_m: 2.3997110593107623e-07

      vdw_overlap_m: 2.228775780111643e-08

      design_overlap_m: 2.3997110593107623e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.8241937395901475e-09

      dashpot_binds: false

      normal_elastic_s: 6.616694775351478e-07

      tangential_elastic_s: 3.8811547751782927e-07

      vdw_well_s: 2.1985150421860634e-07

      automatic_s: 8.794060168744254e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794060168744254e-08

      '
    time_step_s: 8.794060168744254e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 98.628596112
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~10/particles.count~2048/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~10/particles.count~2048/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=10 --set particles.count=2048 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.5764781966001475
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.15875772517238e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.899631335695262e-06
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7091470274663946e-06
    last_window_displacement_d_unit: '1'
    list_builds: 3138
    list_builds_unit: '1'
    particle_steps_per_s: 6431618.541844033
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.028556072179946344
    simulated_time_s_unit: s
    state_hash: 3604f3a548e11724
    steps: 324720
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2648605128500992

      impact_overlap_m: 2.3997110593107623e-07

      vdw_overlap_m: 2.228775780111643e-08

      design_overlap_m: 2.3997110593107623e-07

      contacts_per_particle: 12.0

      dashpot_s: 1.8241937395901475e-09

      dashpot_binds: false

      normal_elastic_s: 6.616694775351478e-07

      tangential_elastic_s: 3.8811547751782927e-07

      vdw_well_s: 2.1985150421860634e-07

      automatic_s: 8.794060168744254e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.794060168744254e-08

      '
    time_step_s: 8.794060168744254e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 103.401471508
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 2048\n  size_distribution: monosized\n  lognormal:\n\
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
box.width_diameters~20/particles.count~4096/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=20 --set particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.636774548960198
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.832153186209855e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.470985564978823e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.1068752898786693e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1735
    list_builds_unit: '1'
    particle_steps_per_s: 5290034.644027473
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07981549223636748
    simulated_time_s_unit: s
    state_hash: 1a3ca74413651de5
    steps: 181525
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
    wall_time_s: 140.55603159
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=20 --set particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.626648566050852
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.81267014215861e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.083602295357358e-05
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3468763229494929e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1710
    list_builds_unit: '1'
    particle_steps_per_s: 5833123.345134641
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06704501347854869
    simulated_time_s_unit: s
    state_hash: 64a57a66dd231ab2
    steps: 152481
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
    wall_time_s: 107.075489494
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=20 --set
      particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2123369399671248e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00013721205250372693
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.0001372457979603578
    last_window_displacement_d_unit: '1'
    list_builds: 2002
    list_builds_unit: '1'
    particle_steps_per_s: 22306294.659772288
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.39376088538755727
    simulated_time_s_unit: s
    state_hash: 43887cf1f5b88465
    steps: 716430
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
    wall_time_s: 131.558653175
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=20 --set
      particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.071099272410514e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0001627231490092796
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 7.584074453735811e-05
    last_window_displacement_d_unit: '1'
    list_builds: 2051
    list_builds_unit: '1'
    particle_steps_per_s: 23435511.833757482
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.34327872059428066
    simulated_time_s_unit: s
    state_hash: 7507be6a69f42b33
    steps: 624580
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
    wall_time_s: 109.166376344
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=20 --set particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 23
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.417605109323887
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.163238157471347e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.4034530206607876e-06
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.841080337138942e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1440
    list_builds_unit: '1'
    particle_steps_per_s: 4525585.146002533
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 5017c604ef9b8c73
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
    wall_time_s: 603.990085633
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-06\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=20 --set particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.474324033013057
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.1602569748674905e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.4798909752458657e-12
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.541155467077186e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1596
    list_builds_unit: '1'
    particle_steps_per_s: 5663486.034899983
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.022844857743957076
    simulated_time_s_unit: s
    state_hash: a193d5ee81740f5a
    steps: 259776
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
    wall_time_s: 187.881272517
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~20/particles.count~4096/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~20/particles.count~4096/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=20 --set particles.count=4096 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.430602775724727
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.683261610400815e-19
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.4040943271256348e-09
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2303295975143363e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1605
    list_builds_unit: '1'
    particle_steps_per_s: 5886029.770065018
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 49eec02c569a3df7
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
    wall_time_s: 169.479467775
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 4096\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 20.0\n  floor:\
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
box.width_diameters~40/particles.count~16384/d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~40/particles.count~16384/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set box.width_diameters=40 --set particles.count=16384 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.79693706101088
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.177684611463634e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.079387841303899e-06
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.012218058870869e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1777
    list_builds_unit: '1'
    particle_steps_per_s: 1455986.1440670383
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07981549223636748
    simulated_time_s_unit: s
    state_hash: 730ecb7f7960ff6e
    steps: 181525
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
    wall_time_s: 2042.723417962
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0001\n  count: 16384\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 40.0\n  floor:\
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
box.width_diameters~40/particles.count~16384/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/finite_size/runs/box.width_diameters~40/particles.count~16384/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set box.width_diameters=40 --set
      particles.count=16384 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1838974972865902e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00012093627370563077
    final_speed_ratio_unit: '1'
    git_revision: 3689f93338d9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 2.8738511126744372e-05
    last_window_displacement_d_unit: '1'
    list_builds: 2203
    list_builds_unit: '1'
    particle_steps_per_s: 7190734.065154493
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.38366445242890196
    simulated_time_s_unit: s
    state_hash: 01cd1d2f7f2fcd1a
    steps: 698060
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
    wall_time_s: 1590.591839154
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 16384\n  size_distribution: monosized\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 40.0\n  floor:\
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
