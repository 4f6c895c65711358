particles: {diameter_m: 1.0e-6, count: 64}
integrator: {scheme: implicit_dashpot, dashpot_solver: conjugate_gradient, dashpot_tolerance: 1.0e-6}
forces: {dashpot_tension: allow}
time_step: {safety_factor: 0.2}
