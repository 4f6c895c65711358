# The paper's scene (Yang, Zou & Yu, PRE 62, 3900, Table I): 1024 monosized spheres
# poured under gravity into a 10 d x 10 d periodic column onto a floor.
# Every key is documented in engine/README.md; units are SI and in the key's name.
# Override any key from the command line: packsim run scenes/paper.yaml --set particles.diameter_m=1e-5

material:
  density_kg_m3: 2500.0        # rho
  youngs_modulus_pa: 1.0e7     # Y
  poisson_ratio: 0.29          # sigma (E = Y / (1 - sigma^2))
  sliding_friction: 0.3        # mu (Eq. 6)
  rolling_friction: 0.002      # mu_r, dimensionless; torque arm mu_r R_i (Eq. 7)
  normal_damping_s: 2.0e-5     # gamma_n (Eq. 5)
  hamaker_j: 6.5e-20           # H_a (Eq. 8)
  min_separation_m: 1.0e-9     # h_min: vdW is held at its h_min value below this gap

particles:
  diameter_m: 1.0e-3           # d, 1e-6 .. 1e-3 in the paper
  count: 1024                  # N
  size_distribution: monosized # monosized | lognormal (median d) | discrete (diameters in d)
  lognormal:                   # used with size_distribution: lognormal
    geometric_std: 1.5         # sigma_g = exp(std of ln D)
    truncation_std: 2.0        # sizes within d sigma_g^(+-t)
  discrete:                    # used with size_distribution: discrete
    diameter_ratios: [1.0]     # D_k / d
    number_fractions: [1.0]    # f_k, summing to 1

box:
  width_diameters: 10.0        # square cross-section L = width * d, periodic in x and y
  floor: true                  # flat floor at z = 0 with the particles' material

initial:
  porosity: 0.94               # of the random loose column, height = N (pi/6) d^3 / ((1-eps) L^2)
  random_speed_m_s: 0.0        # each particle starts at this speed in a random direction (0: at rest)

forces:                        # a force switched off is not in the hot loop at all
  gravity: true                # m g along -z, g = 9.81 m/s^2
  gravity_m_s2: 9.81
  particle:
    normal: true               # Hertz + dashpot, Eq. 5
    tangential: true           # Eq. 6 (partial-slip spring capped at mu |F_n|)
    rolling: true              # Eq. 7
    van_der_waals: true        # Eq. 8
  floor:
    normal: true
    tangential: true
    rolling: true
    van_der_waals: true
  dashpot_tension: allow       # allow (Eq. 5 as printed: the dashpot may pull) | clip (F_n >= 0)
  tangential_law: partial_slip # partial_slip (Eq. 6) | linear_spring (k_t of Eq. 6's start, capped at mu |F_n|)
  normal_law: hertz            # hertz (Eq. 5) | linear (k_n xi_n - c_n v_n) | dmt (Eq. 5 + pull-off H_a Rbar/(6 h_min^2) in contact, van der Waals off); both explicit scheme only
  linear_normal:               # normal_law: linear only
    stiffness_n_m: 1000.0      # k_n
    damping_n_s_m: 0.0         # c_n
  friction_load: eq5           # the |F_n| of Eqs. 6-7: eq5 (as printed) | elastic | elastic_plus_vdw | net

van_der_waals:
  cutoff_gap_m: auto           # gap beyond which F_v is dropped; auto = where |F_v| = tol * m g
  cutoff_force_tolerance: 1.0e-3   # tol for the auto cut-off (fraction of the particle's weight)
  far_update_interval_steps: 1 # pairs listed beyond touching + skin: Eq. 8 re-evaluated every
                               # this many steps and held between (1: every step, the paper's)

time_step:
  value_s: auto                # auto = safety_factor * (smallest limit), or a number of seconds
  safety_factor: 0.05
  max_overlap_fraction: 0.3    # guard: a run stops (exit 3) if an overlap exceeds this x R

integrator:
  scheme: explicit             # explicit: the paper's (velocity Verlet, synchronised velocities)
                               # | implicit_dashpot (the dashpot as backward-Euler impulses)
  contact_velocity: predicted  # the dashpot's velocity: predicted (v + dt a) | half_step
  dashpot_tolerance: 1.0e-6    # implicit_dashpot only: Gauss-Seidel sweeps until the largest
                               # velocity correction < this x the first sweep's (max 50 sweeps)
  dashpot_solver: gauss_seidel # implicit_dashpot only: gauss_seidel | conjugate_gradient
  dashpot_warm_start: true     # conjugate_gradient only: start each solve from the last
                               # impulses (same stopping rule; false: from zero)

neighbour:
  skin_diameters: 0.1          # Verlet skin; list reach = d + vdW cut-off + skin

end:                           # "at rest" definition: see engine/README.md
  window_s: auto               # auto = window_sqrt_d_over_g * sqrt(d/g)
  window_sqrt_d_over_g: 5.0    # the auto window in sqrt(d/g); only when it ends, never the trajectory
  displacement_tolerance_diameters: 1.0e-3   # max displacement of any particle over the window
  speed_tolerance: 1.0e-3      # and max speed < tol * sqrt(g d) at the window's end
  max_time_s: 5.0              # cap on simulated time; the run records why it stopped

output:
  snapshot_times_s: []         # positions and radii stored at these simulated times (Fig. 2)
  timeseries_interval_s: auto  # auto = window_s / 20

run:
  seed: 1                      # initial positions; same seed, build and threads -> same bits
  threads: 1                   # OpenMP threads (packsim --threads overrides)
  progress_interval_wall_s: 10.0
  checkpoint_interval_wall_s: 300.0  # OUT.h5.ckpt every 300 s of wall time (0: only on SIGINT/SIGTERM)
  allow_huge: false            # true: skip the guard against absurd step counts or memory
