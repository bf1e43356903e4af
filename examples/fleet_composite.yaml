# Three robots on composite paths of the planner (line, 90-degree arc, line, with clothoid transitions sized from
# `limits`) in three lanes 4 m apart, turning left together. s is arc length on each path and the consensus makes
# the s_i equal, so the robots are abreast on the first straight but, since the outer lanes are longer in the turn
# (15.7, 22.0, 28.3 m), the inner robot is 6.3 m and 12.6 m ahead of the others after it. To stay abreast through a
# turn, use paths with a common parameter (the concentric circles of fleet_circles_reconfigure.yaml) or offsets.
# Graph: ring (for three robots, every pair).
limits: {v_max: 3.0, a_max: 1.0, omega_max: 1.0, alpha_max: 1.0}
fleet:
  duration: 60
  metrics_from: 45
  robots:
    - start: {x: -1, y: 7, theta: 0}
      s0: -1
      path_start: {x: 0, y: 8}
      path: {segments: [{line: {length: 20}}, {arc: {radius: 10, angle_deg: 90}}, {line: {length: 40}}]}
    - start: {x: 0, y: 3, theta: 0}
      path_start: {x: 0, y: 4}
      path: {segments: [{line: {length: 20}}, {arc: {radius: 14, angle_deg: 90}}, {line: {length: 40}}]}
    - start: {x: 1, y: -1, theta: 0}
      s0: 1
      path_start: {x: 0, y: 0}
      path: {segments: [{line: {length: 20}}, {arc: {radius: 18, angle_deg: 90}}, {line: {length: 40}}]}
  graph: ring
  leader: {theta: 1.5}
