# Reference path with exact geometry: 5 m line, quarter arc of radius 1 m (counter-clockwise), 5 m line.
# transitions: stop keeps the curvature jumps, so the time-optimal profile stops at both of them.
robot: {wheel_radius: 0.05, track_width: 0.4}
limits:
  v_max: 0.2
  a_max: 0.2
  omega_max: 0.7853981633974483
  alpha_max: 0.7853981633974483
transitions: stop
path:
  - line: {length: 5}
  - arc: {radius: 1, angle_deg: 90}
  - line: {length: 5}
