material:
  poisson_ratio: 0.5
