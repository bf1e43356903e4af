# huygens tune examples/planned_trajectories.yaml --controller bang_bang --evaluations 150 --offsets 6 --seed 1
# cost 0.8728365494588282 -> 0.6739596035036056 after 139 evaluations (step tolerance reached); tune_report.json has the details
bang_bang:
  cx_fraction: 0.02
  cx_min_fraction: 0.02
  v_floor: 0.02
  v_rest: 1e-06
  landing_layer: 0.05
  settle_samples: 9.729716289283191
  park_enter: 0.004
  park_leave: 0.002
  park_drive_bearing: 0.1
