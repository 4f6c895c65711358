d_um~1/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.001, 0.002, 0.003] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.777198917280082e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1217
    list_builds_unit: '1'
    particle_steps_per_s: 7474797.1439762255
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
    wall_time_s: 119.313571916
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
      --set output.snapshot_times_s=[0.0, 0.001, 0.002, 0.003] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.3415073308933684e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1275
    list_builds_unit: '1'
    particle_steps_per_s: 7440653.081307947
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
    wall_time_s: 119.861188228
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
      --set output.snapshot_times_s=[0.0, 0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 22
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.629169709412072
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.5843777269771877e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0001054870411266053
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2938369338722097e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1294
    list_builds_unit: '1'
    particle_steps_per_s: 7877876.0259488765
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: e790a8ad825cee8f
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
    wall_time_s: 113.20922257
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
      --set output.snapshot_times_s=[0.0, 0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 22
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.752487013792249
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.3878604046853213e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00017845291005522506
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.024175839150067e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1331
    list_builds_unit: '1'
    particle_steps_per_s: 7592025.103391314
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 9dae490a2a8addeb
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
    wall_time_s: 117.471514419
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
      --set output.snapshot_times_s=[0.0, 0.001, 0.002, 0.003] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 21
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.576515287212202
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.726579104255222e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00011148965779852363
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.2869506559299102e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1297
    list_builds_unit: '1'
    particle_steps_per_s: 6287957.218370815
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0038312994170073443
    simulated_time_s_unit: s
    state_hash: 65fa72ad5a2e6fee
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
    wall_time_s: 141.83452417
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
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.58786674187158e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1550
    list_builds_unit: '1'
    particle_steps_per_s: 6952520.581252131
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
    wall_time_s: 47.346236437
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
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 8.864352565200757e-14
    last_window_displacement_d_unit: '1'
    list_builds: 1549
    list_builds_unit: '1'
    particle_steps_per_s: 6398085.698898481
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
    wall_time_s: 55.123852061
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
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.366313542427453e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1565
    list_builds_unit: '1'
    particle_steps_per_s: 6147572.445191999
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
    wall_time_s: 57.370082723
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
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.424650183229948
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.241745096424537e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.18642388861629e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.518480743849381e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1548
    list_builds_unit: '1'
    particle_steps_per_s: 6806628.927728013
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 7ea513402663b73f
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
    wall_time_s: 48.36099739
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
      --set output.snapshot_times_s=[0.0, 0.0035, 0.007, 0.01] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 15
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.416745475246847
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.511911674063561e-25
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.989126465829775e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.7697436105465545e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1554
    list_builds_unit: '1'
    particle_steps_per_s: 6722530.981375986
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.014134782479370618
    simulated_time_s_unit: s
    state_hash: 32b0b4ca15507a7a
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
    wall_time_s: 48.965967856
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
    particle_steps_per_s: 6102018.645036307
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
    wall_time_s: 28.02631182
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
    particle_steps_per_s: 6130065.787296268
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
    wall_time_s: 27.898024958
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
    particle_steps_per_s: 6544681.103185219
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
    wall_time_s: 24.994634389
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
    particle_steps_per_s: 6797583.0917905485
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
    wall_time_s: 21.877168766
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
    particle_steps_per_s: 6006135.753820248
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
    wall_time_s: 25.997757688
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
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.05, 0.1, 0.2] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.956659819585999e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 27254283.838835493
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
    wall_time_s: 20.706968848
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.05, 0.1, 0.2] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.741302761024893e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 26793160.82804319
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
    wall_time_s: 20.361257607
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1000/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~3/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.05, 0.1, 0.2] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00018847875527316053
    last_window_displacement_d_unit: '1'
    list_builds: 1888
    list_builds_unit: '1'
    particle_steps_per_s: 27875434.03090951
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
    wall_time_s: 20.245538895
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 3\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1000/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~4/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=4 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.05, 0.1, 0.2] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00011338059004008544
    last_window_displacement_d_unit: '1'
    list_builds: 1842
    list_builds_unit: '1'
    particle_steps_per_s: 27323515.43472909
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
    wall_time_s: 20.654752874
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 4\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~1000/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~1000/seed~5/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=5 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.05, 0.1, 0.2] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.148375248730753e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.000202719667152866
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 5.661332844356532e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1823
    list_builds_unit: '1'
    particle_steps_per_s: 27040304.888093174
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3028929887596594
    simulated_time_s_unit: s
    state_hash: 2812cec59e0a0255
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
    wall_time_s: 20.870803102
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.05, 0.1, 0.2]\n  timeseries_interval_s:\
    \ 0.0005048187773461523\nrun:\n  seed: 5\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
d_um~2/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~2/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0015, 0.003, 0.0045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.676385855435957e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1383
    list_builds_unit: '1'
    particle_steps_per_s: 6858814.8609528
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
    wall_time_s: 99.631918912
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
      --set output.snapshot_times_s=[0.0, 0.0015, 0.003, 0.0045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7558978838867294e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1412
    list_builds_unit: '1'
    particle_steps_per_s: 7501470.648288335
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
    wall_time_s: 91.096561606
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
      --set output.snapshot_times_s=[0.0, 0.0015, 0.003, 0.0045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.5064073408411892e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1381
    list_builds_unit: '1'
    particle_steps_per_s: 7579523.233710554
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
    wall_time_s: 90.158522061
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
      --set output.snapshot_times_s=[0.0, 0.0015, 0.003, 0.0045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 7.096341910556152e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1390
    list_builds_unit: '1'
    particle_steps_per_s: 7747810.195099488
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
    wall_time_s: 88.200265867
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
      --set output.snapshot_times_s=[0.0, 0.0015, 0.003, 0.0045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 23
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.13158502028235
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1530828715330466e-13
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.489784680863501e-06
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0253046111598373e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1379
    list_builds_unit: '1'
    particle_steps_per_s: 7762105.526475945
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.005869852309935967
    simulated_time_s_unit: s
    state_hash: 39a2fa14f3898759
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
    wall_time_s: 88.037727552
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
    particle_steps_per_s: 6626325.450736097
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
    wall_time_s: 37.636402306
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
    particle_steps_per_s: 6709346.958168611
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
    wall_time_s: 37.170725483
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
    particle_steps_per_s: 6723184.454863154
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
    wall_time_s: 37.094186764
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
    particle_steps_per_s: 6027617.256462746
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
    wall_time_s: 44.132891479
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
    particle_steps_per_s: 6744343.923110901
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
    wall_time_s: 36.977867756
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
      --set particles.diameter_m=2.000000e-04 --set run.seed=1 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.015, 0.03, 0.045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 3.476166965400145e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1763
    list_builds_unit: '1'
    particle_steps_per_s: 27693007.7952404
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
    wall_time_s: 42.529125488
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n \
    \ timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 1\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~200/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=2 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.015, 0.03, 0.045] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 1.0064614895307462e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1784
    list_builds_unit: '1'
    particle_steps_per_s: 28227624.54428589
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
    wall_time_s: 40.233528627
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n \
    \ timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 2\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~200/seed~3:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~3/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=3 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.193245624919853e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.26785167550307e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.608146608869571e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1851
    list_builds_unit: '1'
    particle_steps_per_s: 27414631.83462255
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.12642584072285312
    simulated_time_s_unit: s
    state_hash: 1877d528d32ace2e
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
    wall_time_s: 42.960900143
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n \
    \ timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 3\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~200/seed~4:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~4/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=4 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.2076591783046654e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.825528782621291e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 0.00017318603665724723
    last_window_displacement_d_unit: '1'
    list_builds: 1786
    list_builds_unit: '1'
    particle_steps_per_s: 24778913.21683977
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.20318438687601398
    simulated_time_s_unit: s
    state_hash: c30f9cf435dfa8f8
    steps: 1848420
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
    wall_time_s: 76.387771061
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n \
    \ timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 4\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~200/seed~5:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~200/seed~5/packing.h5
      --set particles.diameter_m=2.000000e-04 --set run.seed=5 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set output.snapshot_times_s=[0.0,
      0.015, 0.03, 0.045] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.20127731159275e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.726427650368108e-05
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 7.418317673803809e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1763
    list_builds_unit: '1'
    particle_steps_per_s: 29263066.403122675
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.11288021493111887
    simulated_time_s_unit: s
    state_hash: 14485f5240b606ba
    steps: 1026900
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
    wall_time_s: 35.935165323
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
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: [0.0, 0.015, 0.03, 0.045]\n \
    \ timeseries_interval_s: 0.00022576182049286546\nrun:\n  seed: 5\n  threads: 1\n\
    \  progress_interval_wall_s: 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge:\
    \ false\n"
d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/table2_recommended/runs/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.936958647123427e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1509
    list_builds_unit: '1'
    particle_steps_per_s: 6916523.568383283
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
    wall_time_s: 67.302230407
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
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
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
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.1662875437284405e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1499
    list_builds_unit: '1'
    particle_steps_per_s: 6618820.578561879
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
    wall_time_s: 70.329374223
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
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.302458313168199
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.326526584977323e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 7.410622553297983e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.58758538018236e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1526
    list_builds_unit: '1'
    particle_steps_per_s: 5916874.640866413
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 28e727756c6cbef8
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
    wall_time_s: 78.672712942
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
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.12215011659114
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 3.36615145068009e-24
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.202798725968972e-12
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.6832908833876291e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1507
    list_builds_unit: '1'
    particle_steps_per_s: 6572680.071625262
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 167f2c536f2997db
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
    wall_time_s: 70.823020989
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
      --set output.snapshot_times_s=[0.0, 0.0025, 0.005, 0.0075] --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 9.24444432223151
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1354096332530077e-19
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 8.872190724742758e-09
    final_speed_ratio_unit: '1'
    git_revision: f9cc3d56c82e
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 4.490165123511746e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1515
    list_builds_unit: '1'
    particle_steps_per_s: 6871768.09675502
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.009994759351352526
    simulated_time_s_unit: s
    state_hash: 815f33aaf85dd47e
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
    wall_time_s: 67.740535398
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
    particle_steps_per_s: 6431963.338667519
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
    wall_time_s: 31.063526803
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
    particle_steps_per_s: 7040586.545775277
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
    wall_time_s: 23.897691882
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
    particle_steps_per_s: 7059973.072090579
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
    wall_time_s: 23.832095641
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
    particle_steps_per_s: 7183594.9503585445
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
    wall_time_s: 24.885753097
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
    particle_steps_per_s: 7279702.385282635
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
    wall_time_s: 23.112747932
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
