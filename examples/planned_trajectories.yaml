# The experiment of the planned-trajectories paper (Nitulescu, "Controlling a mobile robot along planned
# trajectories"): its robot (R = 5 cm, l_A = 0.4 m), sample time 20 ms, limits v_max = 0.2 m/s,
# a_max = 0.2 m/s^2, omega_max = alpha_max = pi/4, and a target speed of 0.1 m/s (the reference is planned
# under half of every limit). The paper does not give its path's dimensions; this one combines the four
# segment types it names (straight lines, circular arcs, quick turns in place, lane changes) in a course
# of about 11 m, and the robot starts 5 cm to the right of and 5 degrees off the reference.
robot: {wheel_radius: 0.05, track_width: 0.4, encoder: {counts_per_rev: 4096}}
limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7853981633974483, alpha_max: 0.7853981633974483}
start: {x: 0, y: 0, theta_deg: 0}
transitions: clothoid
path:
  - line: {length: 1.5}
  - arc: {radius: 0.8, angle_deg: 90}
  - line: {length: 1.0}
  - lane_change: {offset: -0.4, length: 1.6}
  - line: {length: 0.5}
  - turn: {angle_deg: -90}
  - line: {length: 1.2}
  - arc: {radius: 0.6, angle_deg: -120}
  - line: {length: 0.8}
  - turn: {angle_deg: 150}
  - line: {length: 1.0}
  - arc: {radius: 1.0, angle_deg: 60}
  - line: {length: 0.6}
tracking:
  controller: bang_bang
  estimator: banded   # every controller sees the banded pose, Method A's design (docs/paper_experiment.md)
  sample_time: 0.02
  reference_limits: {v_max: 0.1, a_max: 0.1, omega_max: 0.39269908169872414, alpha_max: 0.39269908169872414}
  start_offset: {x: 0.0, y: -0.05, theta_deg: -5}
