# huygens tune examples/planned_trajectories.yaml --controller bang_bang --evaluations 150 --offsets 6 --seed 1
# cost 0.8041776672577211 -> 0.6750792182196534 after 150 evaluations (evaluation budget reached); tune_report.json has the details
bang_bang:
  cx_fraction: 0.02
  cx_min_fraction: 0.02
  v_floor: 0.02
  v_rest: 1e-06
  settle_samples: 1.0388377391253796
  landing_layer: 0.049888702648994324
  park_enter: 0.004
  park_leave: 0.002
  park_drive_bearing: 0.1
  park_reach: 0.3
