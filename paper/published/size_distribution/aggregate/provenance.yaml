particles.lognormal.geometric_std~1.2/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 2.9777200340056045e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.9084815648501525e-05
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 5.679382081489185e-06
    last_window_displacement_d_unit: '1'
    list_builds: 2202
    list_builds_unit: '1'
    particle_steps_per_s: 7829315.987288598
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.3449615353247755
    simulated_time_s_unit: s
    state_hash: cdb23522992fba52
    steps: 903804
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.4020176841587468

      impact_overlap_m: 3.160497753712584e-05

      vdw_overlap_m: 7.272076754118184e-08

      design_overlap_m: 3.160497753712584e-05

      contacts_per_particle: 12.0

      dashpot_s: 1.1292535774065576e-06

      dashpot_binds: true

      normal_elastic_s: 1.6462711155140086e-05

      tangential_elastic_s: 9.656532782828696e-06

      vdw_well_s: 7.633547435611604e-06

      automatic_s: 3.816773717805802e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.816773717805802e-07

      '
    time_step_s: 3.816773717805802e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 118.218656836
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.4290755906224424e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.816773717805802e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.008413646289102537\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.0004206823144551269\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.2/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.2
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 7.540156418464301e-10
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 9.928805484248185e-05
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 1.591101013230492e-05
    last_window_displacement_d_unit: '1'
    list_builds: 2287
    list_builds_unit: '1'
    particle_steps_per_s: 10467010.704932468
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.37020262327536885
    simulated_time_s_unit: s
    state_hash: 8e1b93baf2a35ae8
    steps: 969936
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.4175847802860848

      impact_overlap_m: 3.18854041583246e-05

      vdw_overlap_m: 7.272076754118184e-08

      design_overlap_m: 3.18854041583246e-05

      contacts_per_particle: 12.0

      dashpot_s: 1.1242768157368215e-06

      dashpot_binds: true

      normal_elastic_s: 1.6426394484999962e-05

      tangential_elastic_s: 9.635230512961573e-06

      vdw_well_s: 7.633547435611604e-06

      automatic_s: 3.816773717805802e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.816773717805802e-07

      '
    time_step_s: 3.816773717805802e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 94.895544238
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.4290755906224424e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.816773717805802e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.008413646289102537\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.0004206823144551269\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.2/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.2 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.925593469405396
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1868109760357436e-17
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.09076981194665e-08
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 5.162652110206852e-08
    last_window_displacement_d_unit: '1'
    list_builds: 1793
    list_builds_unit: '1'
    particle_steps_per_s: 2213993.9480997934
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.02260806744136788
    simulated_time_s_unit: s
    state_hash: 391409085b3bdfbf
    steps: 370196
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.19838340270887553

      impact_overlap_m: 1.3224734334790645e-07

      vdw_overlap_m: 1.9735739543801483e-08

      design_overlap_m: 1.3224734334790645e-07

      contacts_per_particle: 12.0

      dashpot_s: 9.87530980320515e-10

      dashpot_binds: false

      normal_elastic_s: 4.868340942014267e-07

      tangential_elastic_s: 2.8556228352381533e-07

      vdw_well_s: 1.5267633524786787e-07

      automatic_s: 6.107053409914715e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.107053409914715e-08

      '
    time_step_s: 6.107053409914715e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 171.221714809
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.0853209283142068e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.107053409914715e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0011898692691058872\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.949346345529436e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.2/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.2 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 11
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.564068763573891
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.1107435035742064e-14
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 3.411488400517637e-07
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.463062395620642e-07
    last_window_displacement_d_unit: '1'
    list_builds: 1791
    list_builds_unit: '1'
    particle_steps_per_s: 2107923.9239343433
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.02260806744136788
    simulated_time_s_unit: s
    state_hash: 1f6095f0e3bef209
    steps: 370196
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.20058373543846927

      impact_overlap_m: 1.3341948510198628e-07

      vdw_overlap_m: 1.9735739543801483e-08

      design_overlap_m: 1.3341948510198628e-07

      contacts_per_particle: 12.0

      dashpot_s: 9.831834899484693e-10

      dashpot_binds: false

      normal_elastic_s: 4.857612969222977e-07

      tangential_elastic_s: 2.849330128042107e-07

      vdw_well_s: 1.5267633524786787e-07

      automatic_s: 6.107053409914715e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 6.107053409914715e-08

      '
    time_step_s: 6.107053409914715e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 179.837435489
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.0853209283142068e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 6.107053409914715e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0011898692691058872\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 5.949346345529436e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.2/d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.2 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.789452671622936
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.668106465877679e-26
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 5.3061053521462256e-12
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.0613865188906784e-11
    last_window_displacement_d_unit: '1'
    list_builds: 1706
    list_builds_unit: '1'
    particle_steps_per_s: 2509489.5143087176
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.010708867193930901
    simulated_time_s_unit: s
    state_hash: 288039a043ec29c4
    steps: 701334
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.10254129471999784

      impact_overlap_m: 1.950031983052247e-08

      vdw_overlap_m: 1.2425578775900758e-08

      design_overlap_m: 1.950031983052247e-08

      contacts_per_particle: 12.0

      dashpot_s: 8.036618665051409e-11

      dashpot_binds: false

      normal_elastic_s: 1.388808294766538e-07

      tangential_elastic_s: 8.146333068165511e-08

      vdw_well_s: 3.8173207038054984e-08

      automatic_s: 1.5269282815221993e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.5269282815221993e-08

      '
    time_step_s: 1.5269282815221993e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 286.194195243
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.2268553263817033e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.5269282815221993e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0005949346345529436\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.974673172764718e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.2/d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.2/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.2 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 19
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.592549341683135
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 6.679772042147365e-23
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 2.5130887552360103e-11
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 6.515076925054779e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1735
    list_builds_unit: '1'
    particle_steps_per_s: 3765503.229298834
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.010708867193930901
    simulated_time_s_unit: s
    state_hash: 663a4277ac01697c
    steps: 701334
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.10360589865387948

      impact_overlap_m: 1.9662117301083825e-08

      vdw_overlap_m: 1.2425578775900758e-08

      design_overlap_m: 1.9662117301083825e-08

      contacts_per_particle: 12.0

      dashpot_s: 8.003484119263457e-11

      dashpot_binds: false

      normal_elastic_s: 1.385942346789083e-07

      tangential_elastic_s: 8.12952227659092e-08

      vdw_well_s: 3.8173207038054984e-08

      automatic_s: 1.5269282815221993e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 1.5269282815221993e-08

      '
    time_step_s: 1.5269282815221993e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 190.724367223
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.2\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.2268553263817033e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 1.5269282815221993e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0005949346345529436\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.974673172764718e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.5
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.961303345965282e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0003994247505201411
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.334954496998163e-05
    last_window_displacement_d_unit: '1'
    list_builds: 4511
    list_builds_unit: '1'
    particle_steps_per_s: 8470532.995709583
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.4442433278805305
    simulated_time_s_unit: s
    state_hash: 3b7234f69ff97c34
    steps: 1818630
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.7480661042603756

      impact_overlap_m: 2.4131201611185445e-05

      vdw_overlap_m: 6.266872234621879e-08

      design_overlap_m: 2.4131201611185445e-05

      contacts_per_particle: 12.0

      dashpot_s: 4.234768548801999e-07

      dashpot_binds: true

      normal_elastic_s: 1.008139103354532e-05

      tangential_elastic_s: 5.91344172260169e-06

      vdw_well_s: 4.885472337754579e-06

      automatic_s: 2.4427361688772895e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.4427361688772895e-07

      '
    time_step_s: 2.4427361688772895e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 219.868469259
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.2223282169645444e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.4427361688772895e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.006730917031282029\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00033654585156410146\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.5
      --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 0
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 0.0
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.5940408064493946e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.000732939937638838
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 7.389363468968657e-05
    last_window_displacement_d_unit: '1'
    list_builds: 4114
    list_builds_unit: '1'
    particle_steps_per_s: 9852254.012458287
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.4038575708004823
    simulated_time_s_unit: s
    state_hash: 2c1cd13e275bd40c
    steps: 1653300
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 1.7749829721438102

      impact_overlap_m: 2.4428006090650513e-05

      vdw_overlap_m: 6.266872234621879e-08

      design_overlap_m: 2.4428006090650513e-05

      contacts_per_particle: 12.0

      dashpot_s: 4.2089633413626686e-07

      dashpot_binds: true

      normal_elastic_s: 1.005062785067202e-05

      tangential_elastic_s: 5.895396961862057e-06

      vdw_well_s: 4.885472337754579e-06

      automatic_s: 2.4427361688772895e-07

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.4427361688772895e-07

      '
    time_step_s: 2.4427361688772895e-07
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 171.843686969
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 4.2223282169645444e-08\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.4427361688772895e-07\n  safety_factor: 0.05\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: explicit\n  contact_velocity: predicted\n  dashpot_tolerance:\
    \ 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start: true\nneighbour:\n\
    \  skin_diameters: 0.1\nend:\n  window_s: 0.006730917031282029\n  window_sqrt_d_over_g:\
    \ 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance: 0.001\n\
    \  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 0.00033654585156410146\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.5 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 13
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.620659263951947
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.5427894656146178e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.9197983021984434e-05
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.7590987534895194e-06
    last_window_displacement_d_unit: '1'
    list_builds: 2784
    list_builds_unit: '1'
    particle_steps_per_s: 2465144.5762771135
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.026653166999939082
    simulated_time_s_unit: s
    state_hash: 714623f02e52c416
    steps: 681912
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.24742563550742389

      impact_overlap_m: 1.0099931258137786e-07

      vdw_overlap_m: 1.700590817362943e-08

      design_overlap_m: 1.0099931258137786e-07

      contacts_per_particle: 12.0

      dashpot_s: 3.702839886250832e-10

      dashpot_binds: false

      normal_elastic_s: 2.9810762699068934e-07

      tangential_elastic_s: 1.7486099620645169e-07

      vdw_well_s: 9.771483343869546e-08

      automatic_s: 3.908593337547819e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.908593337547819e-08

      '
    time_step_s: 3.908593337547819e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 283.266947664
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.7059302232705551e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.908593337547819e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0009518954152847096\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 4.759477076423548e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.5 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 14
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.138205516254296
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.872941397899073e-11
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 4.534719851174084e-05
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.0158944517578467e-05
    last_window_displacement_d_unit: '1'
    list_builds: 2818
    list_builds_unit: '1'
    particle_steps_per_s: 1964076.3201591172
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.026653166999939082
    simulated_time_s_unit: s
    state_hash: e787124b2b291113
    steps: 681912
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2512290469610971

      impact_overlap_m: 1.0223945907260147e-07

      vdw_overlap_m: 1.700590817362943e-08

      design_overlap_m: 1.0223945907260147e-07

      contacts_per_particle: 12.0

      dashpot_s: 3.6803139737249904e-10

      dashpot_binds: false

      normal_elastic_s: 2.971994874985483e-07

      tangential_elastic_s: 1.7432830880796668e-07

      vdw_well_s: 9.771483343869546e-08

      automatic_s: 3.908593337547819e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 3.908593337547819e-08

      '
    time_step_s: 3.908593337547819e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 355.531237939
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 1.7059302232705551e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 3.908593337547819e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0009518954152847096\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 4.759477076423548e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.5 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 22
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.567138287790238
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.669548236373591e-15
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.8984771844819804e-07
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.00016134970783426947
    last_window_displacement_d_unit: '1'
    list_builds: 2701
    list_builds_unit: '1'
    particle_steps_per_s: 2599622.4869685937
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.012374740859691532
    simulated_time_s_unit: s
    state_hash: b82cc6091e0ce324
    steps: 1266200
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.13020974182291511

      impact_overlap_m: 1.5108364477079776e-08

      vdw_overlap_m: 1.0703415801941421e-08

      design_overlap_m: 1.5108364477079776e-08

      contacts_per_particle: 12.0

      dashpot_s: 2.991819835655534e-11

      dashpot_binds: false

      normal_elastic_s: 8.47370497809151e-08

      tangential_elastic_s: 4.970421283702774e-08

      vdw_well_s: 2.4432832213891033e-08

      automatic_s: 9.773132885556414e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 9.773132885556414e-09

      '
    time_step_s: 9.773132885556414e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 498.768305237
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.88160753816245e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 9.773132885556414e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0004759477076423548\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.379738538211774e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1.5/d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1.5/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.5 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 20
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.296089436459047
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.6577532189365132e-17
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 1.8700799246237846e-08
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.1576206604603018e-07
    last_window_displacement_d_unit: '1'
    list_builds: 2746
    list_builds_unit: '1'
    particle_steps_per_s: 3489882.895776604
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.01285069243121813
    simulated_time_s_unit: s
    state_hash: 73d8abc6992dbb1d
    steps: 1314900
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.1320178930988991

      impact_overlap_m: 1.5275973947442564e-08

      vdw_overlap_m: 1.0703415801941421e-08

      design_overlap_m: 1.5275973947442564e-08

      contacts_per_particle: 12.0

      dashpot_s: 2.9753612959995574e-11

      dashpot_binds: false

      normal_elastic_s: 8.45036514619276e-08

      tangential_elastic_s: 4.956730838079812e-08

      vdw_well_s: 2.4432832213891033e-08

      automatic_s: 9.773132885556414e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 9.773132885556414e-09

      '
    time_step_s: 9.773132885556414e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 385.829188358
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.5\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.88160753816245e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 9.773132885556414e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0004759477076423548\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 2.379738538211774e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~1/d_um~1000/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~1000/seed~1/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.0
      --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 6.956659819585999e-06
    last_window_displacement_d_unit: '1'
    list_builds: 1875
    list_builds_unit: '1'
    particle_steps_per_s: 7339075.504532037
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
    wall_time_s: 76.894347866
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~1/d_um~1000/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~1000/seed~2/packing.h5
      --set particles.diameter_m=1.000000e-03 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=explicit
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted
      --set time_step.safety_factor=0.05 --set end.window_sqrt_d_over_g=1.0 --set
      end.displacement_tolerance_diameters=0.0002 --set particles.lognormal.geometric_std=1.0
      --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted (v* = v(t+dt/2) + dt/2
      a(t)); rolling friction as a non-reversing brake; normal dashpot explicit
    last_window_displacement_d: 4.741302761024893e-05
    last_window_displacement_d_unit: '1'
    list_builds: 1846
    list_builds_unit: '1'
    particle_steps_per_s: 8053618.318662043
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
    wall_time_s: 67.738283623
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 0.001\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~1/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.0 --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 2.935262728460712e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1572
    list_builds_unit: '1'
    particle_steps_per_s: 2954939.4148249226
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
    wall_time_s: 84.396893743
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~1/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.0 --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.226244135043488e-10
    last_window_displacement_d_unit: '1'
    list_builds: 1555
    list_builds_unit: '1'
    particle_steps_per_s: 2238499.024048634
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
    wall_time_s: 111.412484884
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~1/d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.0 --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 1.936958647123427e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1509
    list_builds_unit: '1'
    particle_steps_per_s: 6750229.525194159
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
    wall_time_s: 68.960326304
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~1/d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~1/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=1.0 --threads 1 --resume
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
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.1662875437284405e-09
    last_window_displacement_d_unit: '1'
    list_builds: 1499
    list_builds_unit: '1'
    particle_steps_per_s: 6766497.178997359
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
    wall_time_s: 68.794409636
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 1.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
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
particles.lognormal.geometric_std~2/d_um~20/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~2/d_um~20/seed~1/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=2.0 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 16
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 6.66833102350888
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 1.5678676740023133e-08
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0008898224629426398
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 3.048563521848788e-05
    last_window_displacement_d_unit: '1'
    list_builds: 7144
    list_builds_unit: '1'
    particle_steps_per_s: 2286376.306044745
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.042834682934367964
    simulated_time_s_unit: s
    state_hash: d2452251aaae3ad3
    steps: 1948200
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.39576576041698164

      impact_overlap_m: 8.272480727448682e-08

      vdw_overlap_m: 1.4034793178276146e-08

      design_overlap_m: 8.272480727448682e-08

      contacts_per_particle: 12.0

      dashpot_s: 9.709180547492352e-11

      dashpot_binds: false

      normal_elastic_s: 1.5265003542083326e-07

      tangential_elastic_s: 8.953993406371556e-08

      vdw_well_s: 5.49669989405194e-08

      automatic_s: 2.1986799576207764e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1986799576207764e-08

      '
    time_step_s: 2.1986799576207764e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 872.556831152
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 2.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.5547166035415247e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1986799576207764e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 3.569607807317662e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~2/d_um~20/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~2/d_um~20/seed~2/packing.h5
      --set particles.diameter_m=2.000000e-05 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=2.0 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 17
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 7.210048233108477
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 5.009141285822562e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0005038469575009235
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.0001700523876950654
    last_window_displacement_d_unit: '1'
    list_builds: 7225
    list_builds_unit: '1'
    particle_steps_per_s: 3120266.9853628892
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.0442625056988469
    simulated_time_s_unit: s
    state_hash: f2ce8a9780d6aabe
    steps: 2013140
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.3981407985748127

      impact_overlap_m: 8.312172276106453e-08

      vdw_overlap_m: 1.4034793178276146e-08

      design_overlap_m: 8.312172276106453e-08

      contacts_per_particle: 12.0

      dashpot_s: 9.685971598613301e-11

      dashpot_binds: false

      normal_elastic_s: 1.5246747796389866e-07

      tangential_elastic_s: 8.94328513328685e-08

      vdw_well_s: 5.49669989405194e-08

      automatic_s: 2.1986799576207764e-08

      binding: vdw_well

      design_contact: pair

      chosen_s: 2.1986799576207764e-08

      '
    time_step_s: 2.1986799576207764e-08
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 660.674213993
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 2e-05\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 2.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 2.5547166035415247e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 2.1986799576207764e-08\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.0007139215614635323\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 3.569607807317662e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~2/d_um~5/seed~1:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~2/d_um~5/seed~1/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=1 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=2.0 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 24
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.253347074976439
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 4.315587529624566e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.00046400261458162066
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.0001089857475718569
    last_window_displacement_d_unit: '1'
    list_builds: 6992
    list_builds_unit: '1'
    particle_steps_per_s: 1564236.4407242385
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.019632710830005003
    simulated_time_s_unit: s
    state_hash: ae286fd50588d2f5
    steps: 3570655
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.2106455558878431

      impact_overlap_m: 1.248725667262909e-08

      vdw_overlap_m: 8.827236979797817e-09

      design_overlap_m: 1.248725667262909e-08

      contacts_per_particle: 12.0

      dashpot_s: 7.809387293911087e-12

      dashpot_binds: false

      normal_elastic_s: 4.329264314567385e-08

      tangential_elastic_s: 2.5394166480347642e-08

      vdw_well_s: 1.3745874937514968e-08

      automatic_s: 5.498349975005987e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.498349975005987e-09

      '
    time_step_s: 5.498349975005987e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 2337.470781719
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 2.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 3.517870703000603e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 5.498349975005987e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00035696078073176615\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 1.784803903658831e-05\nrun:\n  seed: 1\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
particles.lognormal.geometric_std~2/d_um~5/seed~2:
  provenance:
    build_type: Release
    command_line: build/engine/packsim run scenes/paper.yaml -o results/size_distribution/runs/particles.lognormal.geometric_std~2/d_um~5/seed~2/packing.h5
      --set particles.diameter_m=5.000000e-06 --set run.seed=2 --set particles.size_distribution=lognormal
      --set particles.lognormal.truncation_std=2.0 --set integrator.scheme=implicit_dashpot
      --set integrator.dashpot_solver=conjugate_gradient --set integrator.contact_velocity=predicted_with_dashpot
      --set time_step.safety_factor=0.4 --set end.window_sqrt_d_over_g=1.0 --set end.displacement_tolerance_diameters=0.0002
      --set particles.lognormal.geometric_std=2.0 --threads 1 --resume
    compiler: GNU 12.2.0
    cxx_flags: ' -O3 -DNDEBUG'
    dashpot_max_sweeps: 27
    dashpot_max_sweeps_unit: '1'
    dashpot_mean_sweeps: 8.547591548329368
    dashpot_mean_sweeps_unit: '1'
    dashpot_sweep_cap_hits: 0
    dashpot_sweep_cap_hits_unit: '1'
    final_kinetic_energy_per_particle_mgd: 8.507250920240018e-09
    final_kinetic_energy_per_particle_mgd_unit: '1'
    final_speed_ratio: 0.0006791934034981501
    final_speed_ratio_unit: '1'
    git_revision: 264e124feb4c
    integrator: velocity Verlet; contact velocity predicted_with_dashpot (v* = 2 v(t+dt/2)
      - v(t), the dashpot impulses included); rolling friction as a non-reversing
      brake; normal dashpot as implicit (backward-Euler) impulses after the kick
    last_window_displacement_d: 0.00015194027668618106
    last_window_displacement_d_unit: '1'
    list_builds: 7027
    list_builds_unit: '1'
    particle_steps_per_s: 1540948.7806717304
    particle_steps_per_s_unit: 1/s
    simulated_time_s: 0.019632710830005003
    simulated_time_s_unit: s
    state_hash: 6dde4eb7bc0d1ea0
    steps: 3570655
    steps_unit: '1'
    stop_reason: settled
    threads: 1
    threads_unit: '1'
    time_step_limits: 'impact_speed_m_s: 0.21176151635303778

      impact_overlap_m: 1.2540152800077744e-08

      vdw_overlap_m: 8.827236979797817e-09

      design_overlap_m: 1.2540152800077744e-08

      contacts_per_particle: 12.0

      dashpot_s: 7.792899341673706e-12

      dashpot_binds: false

      normal_elastic_s: 4.324691713870122e-08

      tangential_elastic_s: 2.5367344975602892e-08

      vdw_well_s: 1.3745874937514968e-08

      automatic_s: 5.498349975005987e-09

      binding: vdw_well

      design_contact: pair

      chosen_s: 5.498349975005987e-09

      '
    time_step_s: 5.498349975005987e-09
    time_step_s_unit: s
    version: 0.1.0
    wall_time_s: 2372.799801307
    wall_time_s_unit: s
  scene_resolved: "material:\n  density_kg_m3: 2500.0\n  youngs_modulus_pa: 1e+07\n\
    \  poisson_ratio: 0.29\n  sliding_friction: 0.3\n  rolling_friction: 0.002\n \
    \ normal_damping_s: 2e-05\n  hamaker_j: 6.5e-20\n  min_separation_m: 1e-09\nparticles:\n\
    \  diameter_m: 5e-06\n  count: 1024\n  size_distribution: lognormal\n  lognormal:\n\
    \    geometric_std: 2.0\n    truncation_std: 2.0\n  discrete:\n    diameter_ratios:\
    \ [1.0]\n    number_fractions: [1.0]\nbox:\n  width_diameters: 10.0\n  floor:\
    \ true\ninitial:\n  porosity: 0.94\n  random_speed_m_s: 0.0\nforces:\n  gravity:\
    \ true\n  gravity_m_s2: 9.81\n  particle:\n    normal: true\n    tangential: true\n\
    \    rolling: true\n    van_der_waals: true\n  floor:\n    normal: true\n    tangential:\
    \ true\n    rolling: true\n    van_der_waals: true\n  dashpot_tension: allow\n\
    \  tangential_law: partial_slip\n  normal_law: hertz\n  linear_normal:\n    stiffness_n_m:\
    \ 1000.0\n    damping_n_s_m: 0.0\n  friction_load: eq5\nvan_der_waals:\n  cutoff_gap_m:\
    \ 3.517870703000603e-06\n  cutoff_force_tolerance: 0.001\n  far_update_interval_steps:\
    \ 1\ntime_step:\n  value_s: 5.498349975005987e-09\n  safety_factor: 0.4\n  max_overlap_fraction:\
    \ 0.3\nintegrator:\n  scheme: implicit_dashpot\n  contact_velocity: predicted_with_dashpot\n\
    \  dashpot_tolerance: 1e-06\n  dashpot_solver: conjugate_gradient\n  dashpot_warm_start:\
    \ true\nneighbour:\n  skin_diameters: 0.1\nend:\n  window_s: 0.00035696078073176615\n\
    \  window_sqrt_d_over_g: 1.0\n  displacement_tolerance_diameters: 0.0002\n  speed_tolerance:\
    \ 0.001\n  max_time_s: 5.0\noutput:\n  snapshot_times_s: []\n  timeseries_interval_s:\
    \ 1.784803903658831e-05\nrun:\n  seed: 2\n  threads: 1\n  progress_interval_wall_s:\
    \ 10.0\n  checkpoint_interval_wall_s: 300.0\n  allow_huge: false\n"
