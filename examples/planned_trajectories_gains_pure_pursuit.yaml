# huygens tune examples/planned_trajectories.yaml --controller pure_pursuit --evaluations 150 --offsets 6 --seed 1
# cost 5.8550386313743985 -> 5.540358451481081 after 150 evaluations (evaluation budget reached); tune_report.json has the details
pure_pursuit:
  lookahead_time: 0.3330161040683962
  lookahead_min: 0.05
  lookahead_max: 0.1
  regulation_radius: 0.47545400943396227
  k_progress: 0.048782492583652706
  rotate_threshold: 0.8
  rotate_release: 0.05
  k_rotate: 2
