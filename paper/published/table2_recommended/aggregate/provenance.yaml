d_um~1/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --set integrator.contact_velocity=predicted_with_dashpot --set output.snapshot_times_s=[0.0,
      0.002, 0.004, 0.008] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 21
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.098534523975193
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.09382068277156e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.526991015880191e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.719513783101456e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1249
    list_builds_unit: '1'
    particle_steps_per_s: 5304226.622681473
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.006385507826586102
    simulated_time_s_unit: s
    state_hash: e5845acbea95e738
    steps: 2903084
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

      automatic_s: 2.1995601321167773e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1995601321167773e-09

      '
    time_step_s: 2.1995601321167773e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 560.456742867
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.728479827375077e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1995601321167773e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: [0.0, 0.002, 0.004, 0.008]\n  timeseries_interval_s:\
    \ 7.981885710176261e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --set integrator.contact_velocity=predicted_with_dashpot --set output.snapshot_times_s=[0.0,
      0.002, 0.004, 0.008] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.557868115424838
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.2037304115032385e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.832279502434954e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.802877106511084e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1271
    list_builds_unit: '1'
    particle_steps_per_s: 5303862.063589172
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.006385507826586102
    simulated_time_s_unit: s
    state_hash: 8f6daeb776dc37cd
    steps: 2903084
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

      automatic_s: 2.1995601321167773e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1995601321167773e-09

      '
    time_step_s: 2.1995601321167773e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 560.492290619
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.728479827375077e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1995601321167773e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: [0.0, 0.002, 0.004, 0.008]\n  timeseries_interval_s:\
    \ 7.981885710176261e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --set integrator.contact_velocity=predicted_with_dashpot --set output.snapshot_times_s=[0.0,
      0.002, 0.004, 0.008] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 21
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.026534196048065
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.192249815036816e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.628441321941808e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.608638600169892e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1289
    list_builds_unit: '1'
    particle_steps_per_s: 5203349.525123817
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.006385507826586102
    simulated_time_s_unit: s
    state_hash: 21ef5c55deff75bc
    steps: 2903084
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

      automatic_s: 2.1995601321167773e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1995601321167773e-09

      '
    time_step_s: 2.1995601321167773e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 571.319385826
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 1e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.728479827375077e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1995601321167773e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: [0.0, 0.002, 0.004, 0.008]\n  timeseries_interval_s:\
    \ 7.981885710176261e-05\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~10/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.494443343553473
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.24876634796297e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.9389305772602828e-12
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.0
    last_window_displacement_d_unit: '1'
    list_builds: 1554
    list_builds_unit: '1'
    particle_steps_per_s: 5578717.11232379
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.02019272228470168
    simulated_time_s_unit: s
    state_hash: e51eab13cd8336db
    steps: 918448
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

      automatic_s: 2.1985700099190893e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1985700099190893e-08

      '
    time_step_s: 2.1985700099190893e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 168.58654436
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
    \ 1\ntime_step:\n  value_s: 2.1985700099190893e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.005048187773461523\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00025240938867307613\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~10/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.54173671236695
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.625318071594372e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.845750966449863e-12
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7105054312137607e-15
    last_window_displacement_d_unit: '1'
    list_builds: 1543
    list_builds_unit: '1'
    particle_steps_per_s: 5488940.107009564
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.02019272228470168
    simulated_time_s_unit: s
    state_hash: 752685e4468fc30a
    steps: 918448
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

      automatic_s: 2.1985700099190893e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1985700099190893e-08

      '
    time_step_s: 2.1985700099190893e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 171.343973634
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
    \ 1\ntime_step:\n  value_s: 2.1985700099190893e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.005048187773461523\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00025240938867307613\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~10/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~10/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.6185924516140275
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.297232347654551e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.373214237907226e-12
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.529431079676073e-13
    last_window_displacement_d_unit: '1'
    list_builds: 1555
    list_builds_unit: '1'
    particle_steps_per_s: 5533030.838654194
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.02019272228470168
    simulated_time_s_unit: s
    state_hash: 851499d6f7626e40
    steps: 918448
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

      automatic_s: 2.1985700099190893e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1985700099190893e-08

      '
    time_step_s: 2.1985700099190893e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 169.978549097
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
    \ 1\ntime_step:\n  value_s: 2.1985700099190893e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.005048187773461523\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00025240938867307613\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~100/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.7928483880296917
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1841169675882254e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.002905759895621e-07
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.764018587607411e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1664
    list_builds_unit: '1'
    particle_steps_per_s: 4886439.3255955605
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07981878994297413
    simulated_time_s_unit: s
    state_hash: 97044aabdf18cb16
    steps: 363065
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 76.085314377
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
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.807483508462672
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6499379500854108e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.600205063107732e-06
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.8720865729958675e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1674
    list_builds_unit: '1'
    particle_steps_per_s: 4916658.892775261
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.07981878994297413
    simulated_time_s_unit: s
    state_hash: a5b8c8f09a74e9a1
    steps: 363065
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 75.617197486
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
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~100/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-04 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.8193977465664353
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1940141194395733e-16
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.2424134518067915e-08
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.269218649987794e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1688
    list_builds_unit: '1'
    particle_steps_per_s: 4663774.9014788745
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11174630592016378
    simulated_time_s_unit: s
    state_hash: 9d25ac90d203fd7f
    steps: 508291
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

      automatic_s: 2.1984710711022581e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1984710711022581e-07

      '
    time_step_s: 2.1984710711022581e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 111.603797408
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
    \ 1\ntime_step:\n  value_s: 2.1984710711022581e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.015963771420352522\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0007981885710176261\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1970945062766461e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.366749119222966e-05
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 5.6936274055011235e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 11064548.926501658
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.353371306245875
    simulated_time_s_unit: s
    state_hash: 37acf42ad0f68875
    steps: 642943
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
    wall_time_s: 59.504085528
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.050481877734615224\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s: 0.002524093886730761\nrun:\n\
    \  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.71110646719674e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00012801913894702657
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.512297914910299e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 10167087.057357399
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.353371306245875
    simulated_time_s_unit: s
    state_hash: 1c033213787548c7
    steps: 642943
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
    wall_time_s: 64.756493003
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.050481877734615224\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s: 0.002524093886730761\nrun:\n\
    \  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~1000/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.203145019642917e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.7312667334330614e-05
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.059544001114373e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1888
    list_builds_unit: '1'
    particle_steps_per_s: 11168072.938894732
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.353371306245875
    simulated_time_s_unit: s
    state_hash: 957be0a251f5566c
    steps: 642943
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
    wall_time_s: 58.952467635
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.050481877734615224\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s: 0.002524093886730761\nrun:\n\
    \  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.159757152374904
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.1411814167720246e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1083528487575057e-09
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2071179184872712e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1389
    list_builds_unit: '1'
    particle_steps_per_s: 5971094.9426195165
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009030471646969306
    simulated_time_s_unit: s
    state_hash: 78da485cbfa5c3e3
    steps: 2053304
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

      automatic_s: 4.398019799780893e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.398019799780893e-09

      '
    time_step_s: 4.398019799780893e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 352.128887661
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
    \ 1\ntime_step:\n  value_s: 4.398019799780893e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.002257618204928654\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00011288091024643272\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.08121081924547
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.4116106846406753e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.28679585735672e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.1837249937144378e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1413
    list_builds_unit: '1'
    particle_steps_per_s: 5668711.716350577
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009030471646969306
    simulated_time_s_unit: s
    state_hash: 6f04a11735491552
    steps: 2053304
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

      automatic_s: 4.398019799780893e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.398019799780893e-09

      '
    time_step_s: 4.398019799780893e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 370.912174235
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
    \ 1\ntime_step:\n  value_s: 4.398019799780893e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.002257618204928654\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00011288091024643272\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~2/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.2601244141150065
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2956442917195505e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.638459523533835e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.496846510206813e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1381
    list_builds_unit: '1'
    particle_steps_per_s: 6016539.921509374
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009030471646969306
    simulated_time_s_unit: s
    state_hash: dfa46de0adebe667
    steps: 2053304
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

      automatic_s: 4.398019799780893e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.398019799780893e-09

      '
    time_step_s: 4.398019799780893e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 349.469162885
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
    \ 1\ntime_step:\n  value_s: 4.398019799780893e-09\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.002257618204928654\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00011288091024643272\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.988444944692173
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4775709396436457e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.6019919864934586e-14
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.900543753532138e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1582
    list_builds_unit: '1'
    particle_steps_per_s: 4836507.908431659
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.028556775704759844
    simulated_time_s_unit: s
    state_hash: 76b74422869923c6
    steps: 649456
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 137.505805971
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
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
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.002356587667217
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.477086504492761e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1808932743881558e-13
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.284483346386982e-13
    last_window_displacement_d_unit: '1'
    list_builds: 1559
    list_builds_unit: '1'
    particle_steps_per_s: 5602105.179308712
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.028556775704759844
    simulated_time_s_unit: s
    state_hash: eed018ddb300a211
    steps: 649456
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 118.714117031
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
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
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~20/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 8
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 5.09787653051169
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6035725895114578e-28
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.9422102637204803e-14
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.232419476939168e-13
    last_window_displacement_d_unit: '1'
    list_builds: 1583
    list_builds_unit: '1'
    particle_steps_per_s: 5321080.969962201
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.028556775704759844
    simulated_time_s_unit: s
    state_hash: d9acebd0c1137b93
    steps: 649456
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

      automatic_s: 4.397030084372127e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 4.397030084372127e-08

      '
    time_step_s: 4.397030084372127e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 124.983709844
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 6.791289154110714e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 4.397030084372127e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.007139215614635323\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00035696078073176615\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~200/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.3220909728187106e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.2000407328099293e-06
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 1.0893830979444755e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1763
    list_builds_unit: '1'
    particle_steps_per_s: 11400406.203112556
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.15803307036651756
    simulated_time_s_unit: s
    state_hash: 250b4e074b7ef45c
    steps: 1437667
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
    wall_time_s: 129.13421951
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0002\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.022576182049286547\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ []\n  timeseries_interval_s: 0.0011288091024643273\nrun:\n  seed: 1\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.7378923226849114e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.589676712218566e-06
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 1.3771142246719293e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1784
    list_builds_unit: '1'
    particle_steps_per_s: 11339247.77608885
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.15803307036651756
    simulated_time_s_unit: s
    state_hash: 2bd1aff8f4bbf085
    steps: 1437667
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
    wall_time_s: 129.830713824
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0002\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.022576182049286547\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ []\n  timeseries_interval_s: 0.0011288091024643273\nrun:\n  seed: 2\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~200/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.05
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.816441560559032e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.3940215947504955e-06
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 9.713714716897835e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1851
    list_builds_unit: '1'
    particle_steps_per_s: 11627384.47426603
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.15803307036651756
    simulated_time_s_unit: s
    state_hash: 66410b37f90d7624
    steps: 1437667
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
    wall_time_s: 126.613536421
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.0002\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor:\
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
    \  skin_diameters: 0.1\nend:\n  window_s: 0.022576182049286547\n  displacement_tolerance_diameters:\
    \ 0.001\n  speed_tolerance: 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s:\
    \ []\n  timeseries_interval_s: 0.0011288091024643273\nrun:\n  seed: 3\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.985010625028872
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.892396091973143e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.101936736618783e-11
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.2050459202519204e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1516
    list_builds_unit: '1'
    particle_steps_per_s: 5192202.664778931
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014278447512785083
    simulated_time_s_unit: s
    state_hash: a8eb03d47320edd2
    steps: 1298820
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

      automatic_s: 1.0993399788103882e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0993399788103882e-08

      '
    time_step_s: 1.0993399788103882e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 256.152952734
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.6337207544822584e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0993399788103882e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0035696078073176613\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00017848039036588308\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.412029380514621
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.46193767766697e-22
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1182954677452949e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.6672175665456545e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1501
    list_builds_unit: '1'
    particle_steps_per_s: 4680016.4362362325
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014278447512785083
    simulated_time_s_unit: s
    state_hash: b9137b7bde70d8c7
    steps: 1298820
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

      automatic_s: 1.0993399788103882e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0993399788103882e-08

      '
    time_step_s: 1.0993399788103882e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 284.18649625
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.6337207544822584e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0993399788103882e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0035696078073176613\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00017848039036588308\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~5/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~3/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.408441123481314
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4930776163387113e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.185729712811658e-10
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.234548164427085e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1514
    list_builds_unit: '1'
    particle_steps_per_s: 5262468.067906176
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014278447512785083
    simulated_time_s_unit: s
    state_hash: a092b94f85c0038c
    steps: 1298820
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

      automatic_s: 1.0993399788103882e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0993399788103882e-08

      '
    time_step_s: 1.0993399788103882e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 252.732870012
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.6337207544822584e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0993399788103882e-08\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0035696078073176613\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.00017848039036588308\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~50/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.174898237413575
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.0686279469267254e-28
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.2894809226142685e-13
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.5300135876874086e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1622
    list_builds_unit: '1'
    particle_steps_per_s: 4785401.826045156
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.056440530779641764
    simulated_time_s_unit: s
    state_hash: 624447150bf3aaeb
    steps: 513450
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

      automatic_s: 1.0992410318364352e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0992410318364352e-07

      '
    time_step_s: 1.0992410318364352e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 109.871116229
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.871451599046924e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0992410318364352e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.011288091024643274\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0005644045512321637\n\
    run:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~50/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=2 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.484949849060278
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.893046086792904e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.9149359513855477e-11
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4195949748145777e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1655
    list_builds_unit: '1'
    particle_steps_per_s: 5053147.555460047
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.056440530779641764
    simulated_time_s_unit: s
    state_hash: 96cb5d1d24e98be2
    steps: 513450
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

      automatic_s: 1.0992410318364352e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0992410318364352e-07

      '
    time_step_s: 1.0992410318364352e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 104.049588881
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.871451599046924e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0992410318364352e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.011288091024643274\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0005644045512321637\n\
    run:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
d_um~50/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~50/seed~3/packing.h5
      --set particles.diameter_m=5.000000e-05 --set run.seed=3 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set time_step.safety_factor=0.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 4.395072548446781
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.2586236082852598e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.5834649152158656e-12
    final_speed_ratio_unit: '1'
    git_revision: 49436accb5c9
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot as implicit
      (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.872847566390622e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1636
    list_builds_unit: '1'
    particle_steps_per_s: 4416259.024616314
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.056440530779641764
    simulated_time_s_unit: s
    state_hash: 16933dfe68655a0b
    steps: 513450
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

      automatic_s: 1.0992410318364352e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.0992410318364352e-07

      '
    time_step_s: 1.0992410318364352e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 119.054872233
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-05\n  count: 1024\nbox:\n  width_diameters: 10.0\n  floor: true\n\
    initial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity: true\n\
    \  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n \
    \   rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.871451599046924e-07\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.0992410318364352e-07\n  safety_factor: 0.2\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.011288091024643274\n\
    \  displacement_tolerance_diameters: 0.001\n  speed_tolerance: 0.001\n  max_time_s:\
    \ 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s: 0.0005644045512321637\n\
    run:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s:\
    \ 300.0\n  allow_huge: false\n"
