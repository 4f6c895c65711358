# A binary mixture in the paper's scene: diameters d and d/2, one large sphere to four small
# ones by number (two thirds of the solid volume in the large ones). Every other key is the
# paper's (scenes/paper.yaml; engine/README.md "Size distributions").
#   packsim run scenes/binary.yaml -o OUT.h5 --set particles.diameter_m=2e-5
particles:
  diameter_m: 1.0e-3
  count: 1024
  size_distribution: discrete
  discrete:
    diameter_ratios: [1.0, 0.5]
    number_fractions: [0.2, 0.8]
