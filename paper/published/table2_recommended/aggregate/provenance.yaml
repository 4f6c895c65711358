d_um~1/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.7770831180462265
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.811795431526538e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.845569103806308e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0893246566416917e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1230
    list_builds_unit: '1'
    particle_steps_per_s: 13296993.648504227
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038313258117289293
    simulated_time_s_unit: s
    state_hash: b663e4cb0f96fc9e
    steps: 580620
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

      automatic_s: 6.598680396350331e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.598680396350331e-09

      '
    time_step_s: 6.598680396350331e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 44.715949924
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
    \ 4\ntime_step:\n  value_s: 6.598680396350331e-09\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.797284799007957
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.274803119229012e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.728435833838761e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.0721102486004726e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1271
    list_builds_unit: '1'
    particle_steps_per_s: 13468777.045713935
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038313258117289293
    simulated_time_s_unit: s
    state_hash: 82dbf34fc49d60c2
    steps: 580620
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

      automatic_s: 6.598680396350331e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.598680396350331e-09

      '
    time_step_s: 6.598680396350331e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 44.145689707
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
    \ 4\ntime_step:\n  value_s: 6.598680396350331e-09\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.7484180703386036
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.4380534067856884e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.5517658722420975e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.880192839020088e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1294
    list_builds_unit: '1'
    particle_steps_per_s: 13322926.694382861
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038313258117289293
    simulated_time_s_unit: s
    state_hash: e7317f96076934f5
    steps: 580620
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

      automatic_s: 6.598680396350331e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.598680396350331e-09

      '
    time_step_s: 6.598680396350331e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 44.62932096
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
    \ 4\ntime_step:\n  value_s: 6.598680396350331e-09\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.7592349557369709
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.0338630567395596e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.365185321608472e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.001413909842182e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1336
    list_builds_unit: '1'
    particle_steps_per_s: 13634670.038615465
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038313258117289293
    simulated_time_s_unit: s
    state_hash: f24f78a39d05559e
    steps: 580620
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

      automatic_s: 6.598680396350331e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.598680396350331e-09

      '
    time_step_s: 6.598680396350331e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 43.608693908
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
    \ 4\ntime_step:\n  value_s: 6.598680396350331e-09\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 1.780482932038166
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1918015156191831e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00010828916456057973
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0042302164336414e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1309
    list_builds_unit: '1'
    particle_steps_per_s: 13702582.575603593
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038313258117289293
    simulated_time_s_unit: s
    state_hash: '2993309387381367'
    steps: 580620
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

      automatic_s: 6.598680396350331e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.598680396350331e-09

      '
    time_step_s: 6.598680396350331e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 43.392652777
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
    \ 4\ntime_step:\n  value_s: 6.598680396350331e-09\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.5872733296624326
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.7356625252432016e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.1651731436867533e-11
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.610370909637846e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1550
    list_builds_unit: '1'
    particle_steps_per_s: 10288618.321966104
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134474679569228
    simulated_time_s_unit: s
    state_hash: c5eb2b1f890a55a0
    steps: 214298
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

      automatic_s: 6.595710029757267e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595710029757267e-08

      '
    time_step_s: 6.595710029757267e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.329469665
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
    \ 1\ntime_step:\n  value_s: 6.595710029757267e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.560716852233805
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6835044564485132e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.2471870540675025e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.1427917867575554e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1538
    list_builds_unit: '1'
    particle_steps_per_s: 10259216.87214155
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134474679569228
    simulated_time_s_unit: s
    state_hash: 9dd6152563fad200
    steps: 214298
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

      automatic_s: 6.595710029757267e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595710029757267e-08

      '
    time_step_s: 6.595710029757267e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.390634736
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
    \ 1\ntime_step:\n  value_s: 6.595710029757267e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.579016136408179
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.551328114176491e-24
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.751925793923525e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.543083509206852e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1549
    list_builds_unit: '1'
    particle_steps_per_s: 10090742.440257171
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134474679569228
    simulated_time_s_unit: s
    state_hash: c9bf6f6f73558f9c
    steps: 214298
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

      automatic_s: 6.595710029757267e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595710029757267e-08

      '
    time_step_s: 6.595710029757267e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.747706793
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
    \ 1\ntime_step:\n  value_s: 6.595710029757267e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.5133141699875874
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.218450153147267e-27
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.583602599629615e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.759824041329242e-14
    last_window_displacement_d_unit: '1'
    list_builds: 1550
    list_builds_unit: '1'
    particle_steps_per_s: 10138306.796678092
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.015144080013824173
    simulated_time_s_unit: s
    state_hash: 3e7d8ff83ccfd6a0
    steps: 229605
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

      automatic_s: 6.595710029757267e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595710029757267e-08

      '
    time_step_s: 6.595710029757267e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 23.191727918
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
    \ 1\ntime_step:\n  value_s: 6.595710029757267e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 9
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.626499080719372
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.581940290737452e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.0226513305288e-11
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.041290656934192e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1553
    list_builds_unit: '1'
    particle_steps_per_s: 10443625.611585487
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134474679569228
    simulated_time_s_unit: s
    state_hash: fc3c00d151f3fe0d
    steps: 214298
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

      automatic_s: 6.595710029757267e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595710029757267e-08

      '
    time_step_s: 6.595710029757267e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 21.012862841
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
    \ 1\ntime_step:\n  value_s: 6.595710029757267e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.690198306135096
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.1393915991569314e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.384658503630706e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.0758310124929896e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1668
    list_builds_unit: '1'
    particle_steps_per_s: 8064255.889232027
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06385679073123618
    simulated_time_s_unit: s
    state_hash: b0ff6f26476f2771
    steps: 96820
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

      automatic_s: 6.595413213306774e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595413213306774e-07

      '
    time_step_s: 6.595413213306774e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.295157312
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
    \ 1\ntime_step:\n  value_s: 6.595413213306774e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.7254404343848675
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1667265344116607e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.1750311541520842e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4838887484159624e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1652
    list_builds_unit: '1'
    particle_steps_per_s: 8080418.817022754
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06704963026779799
    simulated_time_s_unit: s
    state_hash: 194cb16dffdae35a
    steps: 101661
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

      automatic_s: 6.595413213306774e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595413213306774e-07

      '
    time_step_s: 6.595413213306774e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.883997404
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
    \ 1\ntime_step:\n  value_s: 6.595413213306774e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.7304430902706054
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1738841252997186e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.2112672860707135e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0764923741298936e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1649
    list_builds_unit: '1'
    particle_steps_per_s: 7923084.350208693
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.06385679073123618
    simulated_time_s_unit: s
    state_hash: bc43ca239a33d0a8
    steps: 96820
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

      automatic_s: 6.595413213306774e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595413213306774e-07

      '
    time_step_s: 6.595413213306774e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.514274449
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
    \ 1\ntime_step:\n  value_s: 6.595413213306774e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.7082099658013727
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.908049252051207e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011086243930790938
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.215531789430164e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1640
    list_builds_unit: '1'
    particle_steps_per_s: 8495217.409779351
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.05747111165811257
    simulated_time_s_unit: s
    state_hash: 0a47b5a36e7e5e3c
    steps: 87138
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

      automatic_s: 6.595413213306774e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595413213306774e-07

      '
    time_step_s: 6.595413213306774e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 10.504414018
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
    \ 1\ntime_step:\n  value_s: 6.595413213306774e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.011, 0.022, 0.033] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.696642711923374
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.472119377655137e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.31997159038961e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.0427176289423213e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1662
    list_builds_unit: '1'
    particle_steps_per_s: 8522898.141252754
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.060663951194674375
    simulated_time_s_unit: s
    state_hash: 88ff4215e38f105f
    steps: 91979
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

      automatic_s: 6.595413213306774e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595413213306774e-07

      '
    time_step_s: 6.595413213306774e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 11.051907245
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
    \ 1\ntime_step:\n  value_s: 6.595413213306774e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 3
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.1327097135392368
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.40953625787453e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0001733654101315799
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.5971057242482184e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1733
    list_builds_unit: '1'
    particle_steps_per_s: 6548793.240268721
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.28273090129883677
    simulated_time_s_unit: s
    state_hash: 8046a8e91f8ee02b
    steps: 42868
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

      automatic_s: 6.595383533144461e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595383533144461e-06

      '
    time_step_s: 6.595383533144461e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 6.703988715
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
    \ 1\ntime_step:\n  value_s: 6.595383533144461e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 3
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.1367978445460483
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2489725454864385e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00025306498005327215
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.5034379472792297e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1756
    list_builds_unit: '1'
    particle_steps_per_s: 6324673.652537002
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.32312103005581344
    simulated_time_s_unit: s
    state_hash: cd314179cfe3b74b
    steps: 48992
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

      automatic_s: 6.595383533144461e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595383533144461e-06

      '
    time_step_s: 6.595383533144461e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 7.933068104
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
    \ 1\ntime_step:\n  value_s: 6.595383533144461e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 3
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.135252402724643
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.719031785440216e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0001663358114086677
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.888211553620759e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1738
    list_builds_unit: '1'
    particle_steps_per_s: 6752047.16121662
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.28273090129883677
    simulated_time_s_unit: s
    state_hash: ff4776f0a5cf5f8b
    steps: 42868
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

      automatic_s: 6.595383533144461e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595383533144461e-06

      '
    time_step_s: 6.595383533144461e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 6.502194634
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
    \ 1\ntime_step:\n  value_s: 6.595383533144461e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.1044982639485714
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2818169371405186e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011039332182762371
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.0001264608925618183
    last_window_displacement_d_unit: '1'
    list_builds: 1769
    list_builds_unit: '1'
    particle_steps_per_s: 6185565.394637013
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.38370622319127845
    simulated_time_s_unit: s
    state_hash: f4e9c148efee3dc7
    steps: 58178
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

      automatic_s: 6.595383533144461e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595383533144461e-06

      '
    time_step_s: 6.595383533144461e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 9.632148803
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
    \ 1\ntime_step:\n  value_s: 6.595383533144461e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 3
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.1177384557528254
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.139085090733577e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.830968585140387e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.289515321206951e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1814
    list_builds_unit: '1'
    particle_steps_per_s: 6252467.056713197
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.33321856224505764
    simulated_time_s_unit: s
    state_hash: 2c120a8adcdb22df
    steps: 50523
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

      automatic_s: 6.595383533144461e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.595383533144461e-06

      '
    time_step_s: 6.595383533144461e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 8.275387797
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
    \ 1\ntime_step:\n  value_s: 6.595383533144461e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.06478738373426
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.719767635173518e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.249416624213576e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.3772546082042467e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1383
    list_builds_unit: '1'
    particle_steps_per_s: 14642548.566312468
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935966
    simulated_time_s_unit: s
    state_hash: 7716ab20c2b1692e
    steps: 444886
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

      automatic_s: 1.3194059399342676e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3194059399342676e-08

      '
    time_step_s: 1.3194059399342676e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 31.114005252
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
    \ 4\ntime_step:\n  value_s: 1.3194059399342676e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.025796496181044
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.15781804206652e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.6504294796359528e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.2509431672949374e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1417
    list_builds_unit: '1'
    particle_steps_per_s: 14079522.409050647
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935966
    simulated_time_s_unit: s
    state_hash: 21b0a5ac36f19d15
    steps: 444886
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

      automatic_s: 1.3194059399342676e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3194059399342676e-08

      '
    time_step_s: 1.3194059399342676e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 32.358203626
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
    \ 4\ntime_step:\n  value_s: 1.3194059399342676e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 14
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.032113844895097
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.091522209532366e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.671165043693485e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.7734806317464437e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1382
    list_builds_unit: '1'
    particle_steps_per_s: 14257640.011012243
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935966
    simulated_time_s_unit: s
    state_hash: 0fac90240a2411cf
    steps: 444886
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

      automatic_s: 1.3194059399342676e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3194059399342676e-08

      '
    time_step_s: 1.3194059399342676e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 31.95400905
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
    \ 4\ntime_step:\n  value_s: 1.3194059399342676e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.0107982719168507
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.656004439984038e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.238388994836923e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.5240444177120497e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1391
    list_builds_unit: '1'
    particle_steps_per_s: 14727948.702763401
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935966
    simulated_time_s_unit: s
    state_hash: 1aaac835cd9b0d45
    steps: 444886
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

      automatic_s: 1.3194059399342676e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3194059399342676e-08

      '
    time_step_s: 1.3194059399342676e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 30.933723859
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
    \ 4\ntime_step:\n  value_s: 1.3194059399342676e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set van_der_waals.far_update_interval_steps=4 --set output.snapshot_times_s=[0.0,
      0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.026856318247821
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.328878757459084e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.703428798234607e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.3375099229521385e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1378
    list_builds_unit: '1'
    particle_steps_per_s: 14805622.64026022
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935966
    simulated_time_s_unit: s
    state_hash: 6933ed951f53b91f
    steps: 444886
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

      automatic_s: 1.3194059399342676e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3194059399342676e-08

      '
    time_step_s: 1.3194059399342676e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 30.771277301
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
    \ 4\ntime_step:\n  value_s: 1.3194059399342676e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.6550135501355014
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.214354246640834e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.4925723662982077e-10
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.5912493667195348e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1579
    list_builds_unit: '1'
    particle_steps_per_s: 9070991.803839725
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 18cde7df9eb845e8
    steps: 162360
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

      automatic_s: 1.319109025311638e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.319109025311638e-07

      '
    time_step_s: 1.319109025311638e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 18.329287219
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
    \ 1\ntime_step:\n  value_s: 1.319109025311638e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.611258930771126
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.005052277704046e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.213926297486388e-11
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.6587574627949908e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1557
    list_builds_unit: '1'
    particle_steps_per_s: 9102204.453850044
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 7edff1374380257b
    steps: 162360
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

      automatic_s: 1.319109025311638e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.319109025311638e-07

      '
    time_step_s: 1.319109025311638e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 18.266410434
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
    \ 1\ntime_step:\n  value_s: 1.319109025311638e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.599809066272481
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.22375200122701e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.371057253675036e-11
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.830040251756334e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1574
    list_builds_unit: '1'
    particle_steps_per_s: 9230328.837583985
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 00bd90819ba5ace6
    steps: 162360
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

      automatic_s: 1.319109025311638e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.319109025311638e-07

      '
    time_step_s: 1.319109025311638e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 18.012895596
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
    \ 1\ntime_step:\n  value_s: 1.319109025311638e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.5823663463907365
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.5942914951684192e-20
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.545560427865864e-10
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.764838096479395e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1577
    list_builds_unit: '1'
    particle_steps_per_s: 9402503.206413968
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 320e52b4c9a4add3
    steps: 162360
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

      automatic_s: 1.319109025311638e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.319109025311638e-07

      '
    time_step_s: 1.319109025311638e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 17.683025515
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
    \ 1\ntime_step:\n  value_s: 1.319109025311638e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.005, 0.01, 0.015] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 7
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.6580007390983003
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.468340513980949e-19
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.725953026873771e-10
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.31204648907368e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1576
    list_builds_unit: '1'
    particle_steps_per_s: 8980051.348055271
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.021417054134959757
    simulated_time_s_unit: s
    state_hash: 60771b7a885a1e81
    steps: 162360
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

      automatic_s: 1.319109025311638e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.319109025311638e-07

      '
    time_step_s: 1.319109025311638e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 18.514918976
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
    \ 1\ntime_step:\n  value_s: 1.319109025311638e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.4433245690914402
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.8529178439627285e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.899876037948555e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0809101698774638e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1757
    list_builds_unit: '1'
    particle_steps_per_s: 7436047.41655043
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11288021493111887
    simulated_time_s_unit: s
    state_hash: 877f885023c16f0b
    steps: 85575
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

      automatic_s: 1.3190793447983508e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3190793447983508e-06

      '
    time_step_s: 1.3190793447983508e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 11.785288548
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
    \ 1\ntime_step:\n  value_s: 1.3190793447983508e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.457066034775646
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.133962825832297e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.538888532989738e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.561608647430886e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1734
    list_builds_unit: '1'
    particle_steps_per_s: 7268137.015638143
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12191063212560838
    simulated_time_s_unit: s
    state_hash: ac1c452850e432b0
    steps: 92421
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

      automatic_s: 1.3190793447983508e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3190793447983508e-06

      '
    time_step_s: 1.3190793447983508e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 13.022036403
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
    \ 1\ntime_step:\n  value_s: 1.3190793447983508e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.4278017483538954
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.395114297783391e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0001348268515156798
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.503749407330703e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1741
    list_builds_unit: '1'
    particle_steps_per_s: 7095885.113427517
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11739542352836363
    simulated_time_s_unit: s
    state_hash: 5f9541f26b0804ca
    steps: 88998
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

      automatic_s: 1.3190793447983508e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3190793447983508e-06

      '
    time_step_s: 1.3190793447983508e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.844155679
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
    \ 1\ntime_step:\n  value_s: 1.3190793447983508e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.4346144274569634
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.197303264031026e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.9276841853490733e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0006846982123087e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1746
    list_builds_unit: '1'
    particle_steps_per_s: 7293515.592509358
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12191063212560838
    simulated_time_s_unit: s
    state_hash: dbf0b2dbbe35d244
    steps: 92421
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

      automatic_s: 1.3190793447983508e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3190793447983508e-06

      '
    time_step_s: 1.3190793447983508e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.976728836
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
    \ 1\ntime_step:\n  value_s: 1.3190793447983508e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 4
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.458527157913661
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.265987795704575e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.832031816131599e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 9.240707923556042e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1777
    list_builds_unit: '1'
    particle_steps_per_s: 7345259.267648762
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11739542352836363
    simulated_time_s_unit: s
    state_hash: 7b2f4ab619a5ffe7
    steps: 88998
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

      automatic_s: 1.3190793447983508e-06

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.3190793447983508e-06

      '
    time_step_s: 1.3190793447983508e-06
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.408113304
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
    \ 1\ntime_step:\n  value_s: 1.3190793447983508e-06\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.874157751981469
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.486252658881274e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.76237031439609e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.4465378111531293e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1509
    list_builds_unit: '1'
    particle_steps_per_s: 12172506.754167767
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994913258949557
    simulated_time_s_unit: s
    state_hash: f63c3c38f1378fed
    steps: 303058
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

      automatic_s: 3.298019936431164e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.298019936431164e-08

      '
    time_step_s: 3.298019936431164e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 25.495505221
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
    \ 1\ntime_step:\n  value_s: 3.298019936431164e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 12
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.942420262787981
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2338053629048972e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.504715820319342e-10
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.580327679710255e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1492
    list_builds_unit: '1'
    particle_steps_per_s: 11968240.500592906
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994913258949557
    simulated_time_s_unit: s
    state_hash: fcd21795cde0cd5a
    steps: 303058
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

      automatic_s: 3.298019936431164e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.298019936431164e-08

      '
    time_step_s: 3.298019936431164e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 25.930615809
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
    \ 1\ntime_step:\n  value_s: 3.298019936431164e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.8978198892621214
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 9.406123870150486e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.1168928107680897e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.1787945098621695e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1518
    list_builds_unit: '1'
    particle_steps_per_s: 11567030.70355366
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994913258949557
    simulated_time_s_unit: s
    state_hash: 1ac681f9c007921d
    steps: 303058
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

      automatic_s: 3.298019936431164e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.298019936431164e-08

      '
    time_step_s: 3.298019936431164e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 26.830068604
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
    \ 1\ntime_step:\n  value_s: 3.298019936431164e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.9230889796672583
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.0177136730458488e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.446462879063825e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.33490095518895e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1514
    list_builds_unit: '1'
    particle_steps_per_s: 12009572.38322667
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994913258949557
    simulated_time_s_unit: s
    state_hash: 197ac9b7cf943d66
    steps: 303058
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

      automatic_s: 3.298019936431164e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.298019936431164e-08

      '
    time_step_s: 3.298019936431164e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 25.841356518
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
    \ 1\ntime_step:\n  value_s: 3.298019936431164e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 2.910756356868982
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.837924187163133e-21
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.0054311951210333e-09
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.9184361444751486e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1510
    list_builds_unit: '1'
    particle_steps_per_s: 11756635.381614273
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994913258949557
    simulated_time_s_unit: s
    state_hash: e0d736cd5e50a91f
    steps: 303058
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

      automatic_s: 3.298019936431164e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.298019936431164e-08

      '
    time_step_s: 3.298019936431164e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 26.397378382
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
    \ 1\ntime_step:\n  value_s: 3.298019936431164e-08\n  safety_factor: 0.6\n  max_overlap_fraction:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.131455036002131
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.5163006583846278e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.938333339340651e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.1610714025523362e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1616
    list_builds_unit: '1'
    particle_steps_per_s: 8500922.44893466
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.038379560930156396
    simulated_time_s_unit: s
    state_hash: c963fd3d14bb4198
    steps: 116382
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

      automatic_s: 3.2977230955093054e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.2977230955093054e-07

      '
    time_step_s: 3.2977230955093054e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 14.019965267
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
    \ 1\ntime_step:\n  value_s: 3.2977230955093054e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.085528958515922
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4108962157098546e-12
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.3582721142000275e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.040369393254724e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1592
    list_builds_unit: '1'
    particle_steps_per_s: 8806657.855607035
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.03612193969897073
    simulated_time_s_unit: s
    state_hash: 421e265e3c654a0e
    steps: 109536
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

      automatic_s: 3.2977230955093054e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.2977230955093054e-07

      '
    time_step_s: 3.2977230955093054e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 12.737260635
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
    \ 1\ntime_step:\n  value_s: 3.2977230955093054e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.0862461549036793
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1161903279032088e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 6.636032737502261e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.7439038238649491e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1615
    list_builds_unit: '1'
    particle_steps_per_s: 8540322.501837267
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.038379560930156396
    simulated_time_s_unit: s
    state_hash: 1f79e676a7c16a48
    steps: 116382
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

      automatic_s: 3.2977230955093054e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.2977230955093054e-07

      '
    time_step_s: 3.2977230955093054e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 13.955277227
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
    \ 1\ntime_step:\n  value_s: 3.2977230955093054e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 6
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.1818064649172553
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.4441540992841416e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.2994730596701e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.323720108422159e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1608
    list_builds_unit: '1'
    particle_steps_per_s: 8366730.406731247
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.038379560930156396
    simulated_time_s_unit: s
    state_hash: 1582195a4fbb0c1b
    steps: 116382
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

      automatic_s: 3.2977230955093054e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.2977230955093054e-07

      '
    time_step_s: 3.2977230955093054e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 14.244849763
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
    \ 1\ntime_step:\n  value_s: 3.2977230955093054e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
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
      --set time_step.safety_factor=0.6 --set integrator.dashpot_tolerance=0.001 --set
      end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.008, 0.015, 0.023] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 5
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 3.113253481351641
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.578759373988459e-15
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.3546662652278812e-07
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.5228298196670107e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1616
    list_builds_unit: '1'
    particle_steps_per_s: 8122299.56109023
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.040637182161342066
    simulated_time_s_unit: s
    state_hash: 507026f9cb7ff4bb
    steps: 123228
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

      automatic_s: 3.2977230955093054e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.2977230955093054e-07

      '
    time_step_s: 3.2977230955093054e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 15.536591389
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
    \ 1\ntime_step:\n  value_s: 3.2977230955093054e-07\n  safety_factor: 0.6\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 0.001\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0022576182049286546\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.008, 0.015, 0.023]\n\
    \  timeseries_interval_s: 0.00011288091024643273\nrun:\n  seed: 5\n  threads:\
    \ 1\n  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n \
    \ allow_huge: false\n"
