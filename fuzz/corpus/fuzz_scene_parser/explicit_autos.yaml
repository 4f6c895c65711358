van_der_waals:
  cutoff_gap_m: 1e-7
time_step:
  value_s: 1e-8
end:
  window_s: 0.1
output:
  snapshot_times_s: [0.0, 0.5, 1.0]
  timeseries_interval_s: 0.01
