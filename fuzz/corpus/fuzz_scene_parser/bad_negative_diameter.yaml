particles:
  diameter_m: -1e-6
