particles:
  count: 1e9
