# A lognormal powder in the paper's scene: median diameter d, geometric standard deviation
# 1.5, sizes within d 1.5^(+-2) (0.44 d to 2.25 d). Every other key is the paper's
# (scenes/paper.yaml; engine/README.md "Size distributions").
#   packsim run scenes/lognormal.yaml -o OUT.h5 --set particles.diameter_m=2e-5
particles:
  diameter_m: 1.0e-3
  count: 1024
  size_distribution: lognormal
  lognormal:
    geometric_std: 1.5
    truncation_std: 2.0
