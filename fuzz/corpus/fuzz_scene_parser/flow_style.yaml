forces:
  particle:
    van_der_waals: false
  floor: {normal: true, rolling: false}
  dashpot_tension: clip
integrator: {contact_velocity: half_step}
