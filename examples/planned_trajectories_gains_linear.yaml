# huygens tune examples/planned_trajectories.yaml --controller linear --evaluations 150 --offsets 6 --seed 1
# cost 0.6842215044253679 -> 0.6492557283418324 after 120 evaluations (step tolerance reached); tune_report.json has the details
linear:
  k_x: 3.001451137485351
  k_y: 6.947063627320308
  k_phi: 2.020858929302285
