d_um~1/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.727039902448434
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1439398201335925e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.1741778297195254e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.60016684198022e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1217
    list_builds_unit: '1'
    particle_steps_per_s: 11713600.444993507
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 3d65a9cdfd2f5af2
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
    wall_time_s: 76.138441615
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.001, 0.002, 0.003]\n\
    \  timeseries_interval_s: 1.5963771420352523e-05\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~1/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.6940220960726768
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.689539511906235e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.340134704348869e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.9859873833119153e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1273
    list_builds_unit: '1'
    particle_steps_per_s: 11787913.535759335
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 5f89478b83cd8102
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
    wall_time_s: 75.658521539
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.001, 0.002, 0.003]\n\
    \  timeseries_interval_s: 1.5963771420352523e-05\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~1/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.6981120051807046
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.761136188039711e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00017144818935695773
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.326483185191469e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1293
    list_builds_unit: '1'
    particle_steps_per_s: 11570941.245001117
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 02f8d4cb6eea6d67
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
    wall_time_s: 77.07761932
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.001, 0.002, 0.003]\n\
    \  timeseries_interval_s: 1.5963771420352523e-05\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~1/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.6957467012046976
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.859756749257362e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0002228973944735553
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.410135788477736e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1330
    list_builds_unit: '1'
    particle_steps_per_s: 11391348.61073713
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: b4b9da95a35f91e0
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
    wall_time_s: 78.292385663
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.001, 0.002, 0.003]\n\
    \  timeseries_interval_s: 1.5963771420352523e-05\nrun:\n  seed: 4\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~1/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~5/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.7174741998153684
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.635466012608322e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00015116276324405386
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.9296019007298043e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1302
    list_builds_unit: '1'
    particle_steps_per_s: 11541990.592685977
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: ddf42ac31e13a89e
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
    wall_time_s: 77.270677831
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00031927542840705044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.001, 0.002, 0.003]\n\
    \  timeseries_interval_s: 1.5963771420352523e-05\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.1348948838714095
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.508678404804059e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.954184867099668e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.161260359292148e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1553
    list_builds_unit: '1'
    particle_steps_per_s: 10887074.311986364
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 8e18abe12c99b694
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
    wall_time_s: 30.236358526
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0035, 0.007,\
    \ 0.01]\n  timeseries_interval_s: 5.048187773461523e-05\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.103139173878689
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.082666436547436e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.268299453249408e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.144887003440543e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1538
    list_builds_unit: '1'
    particle_steps_per_s: 10948408.233523939
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 2e8fbbc20d38eadb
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
    wall_time_s: 30.066417453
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0035, 0.007,\
    \ 0.01]\n  timeseries_interval_s: 5.048187773461523e-05\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~10/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.2326306926237245
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2566560211917383e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.7199157456911434e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.8117581218579407e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1562
    list_builds_unit: '1'
    particle_steps_per_s: 10020123.427176194
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144409799325662
    simulated_time_s_unit: s
    state_hash: 3703f4f061bff6d7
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
    wall_time_s: 35.198176531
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0035, 0.007,\
    \ 0.01]\n  timeseries_interval_s: 5.048187773461523e-05\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~10/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.1076017097314077
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.3876963698270942e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.638724131943047e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.222164902354721e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1558
    list_builds_unit: '1'
    particle_steps_per_s: 10975810.85735771
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 3b00b30bdd2338be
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
    wall_time_s: 29.991347474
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0035, 0.007,\
    \ 0.01]\n  timeseries_interval_s: 5.048187773461523e-05\nrun:\n  seed: 4\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~10/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~5/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.0268861693015694
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.113633394753967e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1932929551979197e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.877907531704919e-14
    last_window_displacement_d_unit: '1'
    list_builds: 1556
    list_builds_unit: '1'
    particle_steps_per_s: 10577933.653844057
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144409799325662
    simulated_time_s_unit: s
    state_hash: 3c223ba398015c9b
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
    wall_time_s: 33.342119023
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0010096375546923045\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0035, 0.007,\
    \ 0.01]\n  timeseries_interval_s: 5.048187773461523e-05\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.682707842995128e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1694
    list_builds_unit: '1'
    particle_steps_per_s: 6450386.717256861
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
    wall_time_s: 26.512655301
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.011, 0.022, 0.033]\n\
    \  timeseries_interval_s: 0.00015963771420352522\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~100/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.328163874172918e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1650
    list_builds_unit: '1'
    particle_steps_per_s: 6471292.038878639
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
    wall_time_s: 26.426990957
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.011, 0.022, 0.033]\n\
    \  timeseries_interval_s: 0.00015963771420352522\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~100/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.781000153084953e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1677
    list_builds_unit: '1'
    particle_steps_per_s: 6637514.353390562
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
    wall_time_s: 24.645038489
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.011, 0.022, 0.033]\n\
    \  timeseries_interval_s: 0.00015963771420352522\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~100/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.6964391354480173e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1686
    list_builds_unit: '1'
    particle_steps_per_s: 6956178.492252309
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
    wall_time_s: 21.378341592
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.011, 0.022, 0.033]\n\
    \  timeseries_interval_s: 0.00015963771420352522\nrun:\n  seed: 4\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~100/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~5/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.508978167771723
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.987258318286339e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.969197711668093e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.2277397793526535e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1683
    list_builds_unit: '1'
    particle_steps_per_s: 6873487.129166842
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06704501347854869
    simulated_time_s_unit: s
    state_hash: 2ec82a3fbcdeb825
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
    wall_time_s: 22.717239321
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.011, 0.022, 0.033]\n\
    \  timeseries_interval_s: 0.00015963771420352522\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.224287580886013
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.0075231177349485e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00017649575239351239
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.1615171926341871e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1849
    list_builds_unit: '1'
    particle_steps_per_s: 6392793.434404926
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.2826693443858608
    simulated_time_s_unit: s
    state_hash: 35ad0ef1bf21dbb7
    steps: 64288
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

      dashpot_binds: false

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 4.3969223554296415e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969223554296415e-06

      '
    time_step_s: 4.3969223554296415e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 10.298631732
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
    \ 1\ntime_step:\n  value_s: 4.3969223554296415e-06\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n\
    \  timeseries_interval_s: 0.0005048187773461523\nrun:\n  seed: 1\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.261580699352912
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.0610262266736788e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00031163211061820226
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.193619120440194e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1933
    list_builds_unit: '1'
    particle_steps_per_s: 6191327.821363239
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.2826693443858608
    simulated_time_s_unit: s
    state_hash: 4d5bd24b070e198b
    steps: 64288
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

      dashpot_binds: false

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 4.3969223554296415e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969223554296415e-06

      '
    time_step_s: 4.3969223554296415e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 10.633709923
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
    \ 1\ntime_step:\n  value_s: 4.3969223554296415e-06\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n\
    \  timeseries_interval_s: 0.0005048187773461523\nrun:\n  seed: 2\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~1000/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.210458240946046
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2973524031148528e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00024164591068901028
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.907384597820788e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1971
    list_builds_unit: '1'
    particle_steps_per_s: 5895891.475149805
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.33314601302619307
    simulated_time_s_unit: s
    state_hash: 0f5504e681d13ed9
    steps: 75768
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

      dashpot_binds: false

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 4.3969223554296415e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969223554296415e-06

      '
    time_step_s: 4.3969223554296415e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 13.160349557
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
    \ 1\ntime_step:\n  value_s: 4.3969223554296415e-06\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n\
    \  timeseries_interval_s: 0.0005048187773461523\nrun:\n  seed: 3\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~1000/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.2055000544425085
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.5427944976592963e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011696874551835451
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.8446781206415054e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1811
    list_builds_unit: '1'
    particle_steps_per_s: 6211409.873649739
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.32305067929812664
    simulated_time_s_unit: s
    state_hash: 2919f33d15e69c0a
    steps: 73472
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

      dashpot_binds: false

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 4.3969223554296415e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969223554296415e-06

      '
    time_step_s: 4.3969223554296415e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.113388602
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
    \ 1\ntime_step:\n  value_s: 4.3969223554296415e-06\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n\
    \  timeseries_interval_s: 0.0005048187773461523\nrun:\n  seed: 4\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~1000/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~5/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.2081228222996514
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2007617023504027e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.54190549449121e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.9075305140732738e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1790
    list_builds_unit: '1'
    particle_steps_per_s: 6223914.491179819
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3028600118419937
    simulated_time_s_unit: s
    state_hash: 284c32a62ecd016c
    steps: 68880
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

      dashpot_binds: false

      normal_elastic_s: 2.397893637947007e-05

      tangential_elastic_s: 1.4065325149886955e-05

      vdw_well_s: 1.0992305888574103e-05

      automatic_s: 4.3969223554296415e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.3969223554296415e-06

      '
    time_step_s: 4.3969223554296415e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 11.333530852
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
    \ 1\ntime_step:\n  value_s: 4.3969223554296415e-06\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.010096375546923044\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n\
    \  timeseries_interval_s: 0.0005048187773461523\nrun:\n  seed: 5\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.9060763131828529
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.2466330066438496e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.1435806361160165e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.472659159920628e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1384
    list_builds_unit: '1'
    particle_steps_per_s: 13438077.933312813
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 3d6ef2278245ae16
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
    wall_time_s: 50.853114755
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0015, 0.003,\
    \ 0.0045]\n  timeseries_interval_s: 2.2576182049286543e-05\nrun:\n  seed: 1\n\
    \  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.9150201774536997
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.373645713749681e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.2525799204688074e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2739113886640885e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1417
    list_builds_unit: '1'
    particle_steps_per_s: 13272375.48858296
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 0bc148d36319dd36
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
    wall_time_s: 51.487958281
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0015, 0.003,\
    \ 0.0045]\n  timeseries_interval_s: 2.2576182049286543e-05\nrun:\n  seed: 2\n\
    \  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.883185804902829
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.606344815794794e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.0633957756735533e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.012915393164795e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1382
    list_builds_unit: '1'
    particle_steps_per_s: 13383146.268681934
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: d34a71681fca8998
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
    wall_time_s: 51.061860513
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0015, 0.003,\
    \ 0.0045]\n  timeseries_interval_s: 2.2576182049286543e-05\nrun:\n  seed: 3\n\
    \  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.8812946837317126
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.43965593986893e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.896294813267151e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4809501488735773e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1390
    list_builds_unit: '1'
    particle_steps_per_s: 13390513.207824485
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 6e6f95dbe6bc940b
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
    wall_time_s: 51.033761874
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0015, 0.003,\
    \ 0.0045]\n  timeseries_interval_s: 2.2576182049286543e-05\nrun:\n  seed: 4\n\
    \  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~5/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.9056664703616957
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.462994600903249e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.2637654444918797e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.7231330467426368e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1380
    list_builds_unit: '1'
    particle_steps_per_s: 13471226.196023827
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 3a86716cff016e19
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
    wall_time_s: 50.727970896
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00045152364098573086\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0015, 0.003,\
    \ 0.0045]\n  timeseries_interval_s: 2.2576182049286543e-05\nrun:\n  seed: 5\n\
    \  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.935262728460712e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1572
    list_builds_unit: '1'
    particle_steps_per_s: 6832440.817557119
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
    wall_time_s: 36.501223508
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.005, 0.01, 0.015]\n\
    \  timeseries_interval_s: 7.139215614635324e-05\nrun:\n  seed: 1\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.226244135043488e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1555
    list_builds_unit: '1'
    particle_steps_per_s: 6840298.507901177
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
    wall_time_s: 36.459081657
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.005, 0.01, 0.015]\n\
    \  timeseries_interval_s: 7.139215614635324e-05\nrun:\n  seed: 2\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~20/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.4375150586481526e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1569
    list_builds_unit: '1'
    particle_steps_per_s: 6708231.678766899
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
    wall_time_s: 37.176857508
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.005, 0.01, 0.015]\n\
    \  timeseries_interval_s: 7.139215614635324e-05\nrun:\n  seed: 3\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~20/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.6964519938365175e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1586
    list_builds_unit: '1'
    particle_steps_per_s: 6442417.122107693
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
    wall_time_s: 41.29139017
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.005, 0.01, 0.015]\n\
    \  timeseries_interval_s: 7.139215614635324e-05\nrun:\n  seed: 4\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~20/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~5/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.035975609756098
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4537617699303958e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.694212264540402e-11
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.345815088462771e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1566
    list_builds_unit: '1'
    particle_steps_per_s: 6845281.095896747
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: f171280c7cbcf52a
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
    wall_time_s: 36.432553764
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.005, 0.01, 0.015]\n\
    \  timeseries_interval_s: 7.139215614635324e-05\nrun:\n  seed: 5\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~200/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.012740618680248
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.779415506356379e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.086102753508759e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.206687302761093e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1748
    list_builds_unit: '1'
    particle_steps_per_s: 6505553.954737898
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11740685554935187
    simulated_time_s_unit: s
    state_hash: 90e80424a692a1e0
    steps: 133510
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

      dashpot_binds: false

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 8.793862298655672e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793862298655672e-07

      '
    time_step_s: 8.793862298655672e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.015918608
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
    \ 1\ntime_step:\n  value_s: 8.793862298655672e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n\
    \  timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.0345741891993105
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.354679536526765e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.780872964881453e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.831564386851586e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1721
    list_builds_unit: '1'
    particle_steps_per_s: 6434480.011295779
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11740685554935187
    simulated_time_s_unit: s
    state_hash: 508f61d3070de1bb
    steps: 133510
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

      dashpot_binds: false

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 8.793862298655672e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793862298655672e-07

      '
    time_step_s: 8.793862298655672e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.248041801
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
    \ 1\ntime_step:\n  value_s: 8.793862298655672e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n\
    \  timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.018389685390995
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6943852528463468e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.489919439116609e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.778413953760264e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1796
    list_builds_unit: '1'
    particle_steps_per_s: 6205628.37025709
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.13095380042043095
    simulated_time_s_unit: s
    state_hash: 2ed0a937c4bca254
    steps: 148915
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

      dashpot_binds: false

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 8.793862298655672e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793862298655672e-07

      '
    time_step_s: 8.793862298655672e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 24.573634031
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
    \ 1\ntime_step:\n  value_s: 8.793862298655672e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n\
    \  timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.022683694105311
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2673922396149996e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00010119762258145654
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.024411987327923e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1755
    list_builds_unit: '1'
    particle_steps_per_s: 6466858.71147262
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11740685554935187
    simulated_time_s_unit: s
    state_hash: a9e5cf36085e4d61
    steps: 133510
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

      dashpot_binds: false

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 8.793862298655672e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793862298655672e-07

      '
    time_step_s: 8.793862298655672e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.141663582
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
    \ 1\ntime_step:\n  value_s: 8.793862298655672e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n\
    \  timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 4\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~5/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.016194881068299
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.592701209825746e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.35443076153386e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.087025154167196e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1747
    list_builds_unit: '1'
    particle_steps_per_s: 6284021.524235817
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12643815213007126
    simulated_time_s_unit: s
    state_hash: a755d5c5bfcf267b
    steps: 143780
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

      dashpot_binds: false

      normal_elastic_s: 5.633222251557771e-06

      tangential_elastic_s: 3.304279278941453e-06

      vdw_well_s: 2.198465574663918e-06

      automatic_s: 8.793862298655672e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 8.793862298655672e-07

      '
    time_step_s: 8.793862298655672e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 23.430316471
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
    \ 1\ntime_step:\n  value_s: 8.793862298655672e-07\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.004515236409857309\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n\
    \  timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 10
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.6112125478463635
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.589990901845494e-24
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.929770849929182e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.7054245960565e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1508
    list_builds_unit: '1'
    particle_steps_per_s: 12180565.69949564
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: cd73530936458691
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
    wall_time_s: 38.216876684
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0025, 0.005,\
    \ 0.0075]\n  timeseries_interval_s: 3.569607807317662e-05\nrun:\n  seed: 1\n \
    \ threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 10
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.6693486295041575
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.090352656150123e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.7042207431746457e-09
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.8884365458502737e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1499
    list_builds_unit: '1'
    particle_steps_per_s: 12182345.125812927
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 2e5fd25f4f32afd8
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
    wall_time_s: 38.211257557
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0025, 0.005,\
    \ 0.0075]\n  timeseries_interval_s: 3.569607807317662e-05\nrun:\n  seed: 2\n \
    \ threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~3/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 10
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.6262187073782393
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.0287830962656387e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.5919527817642826e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.387090745604091e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1522
    list_builds_unit: '1'
    particle_steps_per_s: 12215309.427089943
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: a5427fb8b22fb6b8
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
    wall_time_s: 38.108132592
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0025, 0.005,\
    \ 0.0075]\n  timeseries_interval_s: 3.569607807317662e-05\nrun:\n  seed: 3\n \
    \ threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~4/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 10
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.6907508029389766
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.897624479081483e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.6075568421618783e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.203975240735159e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1518
    list_builds_unit: '1'
    particle_steps_per_s: 12171232.269094057
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 83d3d87df88d9c8d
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
    wall_time_s: 38.246161343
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0025, 0.005,\
    \ 0.0075]\n  timeseries_interval_s: 3.569607807317662e-05\nrun:\n  seed: 4\n \
    \ threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~5/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set integrator.dashpot_tolerance=0.001 --set output.snapshot_times_s=[0.0,
      0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 10
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.641678032469532
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.863799608000884e-18
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.8258160172458326e-08
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7500946925037755e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1517
    list_builds_unit: '1'
    particle_steps_per_s: 12451347.716969144
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: cae375c2f5d2254d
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
    wall_time_s: 37.38573601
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
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.0025, 0.005,\
    \ 0.0075]\n  timeseries_interval_s: 3.569607807317662e-05\nrun:\n  seed: 5\n \
    \ threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~50/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4828010710257328e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1625
    list_builds_unit: '1'
    particle_steps_per_s: 6570558.24573725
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
    wall_time_s: 30.408274403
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~50/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.308886476349491e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1599
    list_builds_unit: '1'
    particle_steps_per_s: 7406143.185552012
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
    wall_time_s: 22.718116283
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~50/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~3/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.292044015970396
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.563006051306691e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.8005844511348525e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.924767630828607e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1600
    list_builds_unit: '1'
    particle_steps_per_s: 7339912.720164111
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.03612193969897073
    simulated_time_s_unit: s
    state_hash: 1727d0adc54f6118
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
    wall_time_s: 22.923115416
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~50/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~4/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=4 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.261122854049595
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.8205736286122054e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.3030348460826677e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.790318537398482e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1617
    list_builds_unit: '1'
    particle_steps_per_s: 7150146.258535915
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0383795609301564
    simulated_time_s_unit: s
    state_hash: f6887406a1791131
    steps: 174573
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
    wall_time_s: 25.002135033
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 4\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~50/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~5/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=5 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.298954985879832
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.294873928246162e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.442502201261173e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.390002795898916e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1614
    list_builds_unit: '1'
    particle_steps_per_s: 7429195.570838435
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.03612193969897073
    simulated_time_s_unit: s
    state_hash: 7a3c36aed59a806c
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
    wall_time_s: 22.647624716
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
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
