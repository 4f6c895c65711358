particles:
  diameter_m: 1.0e-6
  count: 64
run:
  seed: 3
