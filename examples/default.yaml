# The bundled default scenario (scripts/demo): every segment type once or more. Keys: docs/scenario.md.
robot:
  wheel_radius: 0.05   # R [m]
  track_width: 0.4     # l_A [m]
limits:
  v_max: 0.2                        # [m/s]
  a_max: 0.2                        # [m/s^2]
  omega_max: 0.7853981633974483     # pi/4 [rad/s]
  alpha_max: 0.7853981633974483     # pi/4 [rad/s^2]
start: {x: 0, y: 0, theta: 0}
transitions: clothoid
path:
  - line: {length: 2}
  - arc: {radius: 1, angle_deg: 90}
  - lane_change: {offset: 0.5, length: 2}
  - line: {length: 1}
  - turn: {angle_deg: -90}
  - line: {length: 1.5}
  - arc: {radius: 0.8, angle_deg: -120}
  - line: {length: 1}
tracking:            # huygens track / compare (docs/scenario.md); the reference runs at half the limits
  controller: linear
  start_offset: {x: 0, y: 0.05, theta_deg: 5}   # the robot starts 5 cm left of and 5 deg off the reference
