material: {density_kg_m3: [1, 2]}
