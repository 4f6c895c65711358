material:
  density_kg_m3: .nan
