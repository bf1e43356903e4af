# huygens tune examples/planned_trajectories.yaml --controller bang_bang --evaluations 150 --offsets 6 --seed 1
# cost 0.8536168034377781 -> 0.6723123699366786 after 150 evaluations (evaluation budget reached); tune_report.json has the details
bang_bang:
  cx_fraction: 0.020013157209809597
  cx_min_fraction: 0.020013157209809597
  v_floor: 0.02
  v_rest: 1e-06
  settle_samples: 1.0536784532198895
  landing_layer: 0.04999970097250433
  park_enter: 0.004
  park_leave: 0.002
  park_drive_bearing: 0.1
