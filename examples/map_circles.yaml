# A cluttered field of 25 circular obstacles (route search, docs/route_planning.md), corner to corner. Three of them
# sit on the start-goal diagonal, so the route weaves; start and goal headings (0, 90 deg) are not along it.
# (The earlier 22-circle field with both headings at 45 deg had a nearly free diagonal: no trajectory could be more
# than 1.98 % faster than its composite one; docs/trajectory_optimisation.md.)
# Run: huygens plan examples/map_circles.yaml -o out/map_circles. Keys: docs/scenario.md.
robot:
  wheel_radius: 0.05     # R [m]
  track_width: 0.4       # l_A [m]
  footprint_radius: 0.25 # the disc that holds the robot [m]
limits:
  v_max: 0.2                        # [m/s]
  a_max: 0.2                        # [m/s^2]
  omega_max: 0.7853981633974483     # pi/4 [rad/s]
  alpha_max: 0.7853981633974483     # pi/4 [rad/s^2]
start: {x: 0.7, y: 0.7, theta_deg: 0}
goal: {x: 9.3, y: 9.3, theta_deg: 90}
map:
  bounds: [0, 0, 10, 10]
  clearance: 0.05
  obstacles:
    - {x: 5.98, y: 6.93, r: 0.53}
    - {x: 8.54, y: 6.92, r: 0.57}
    - {x: 1.23, y: 4.72, r: 0.58}
    - {x: 6.19, y: 8.21, r: 0.29}
    - {x: 4.75, y: 2.97, r: 0.44}
    - {x: 5.59, y: 1.1, r: 0.33}
    - {x: 3.24, y: 8.33, r: 0.52}
    - {x: 2.28, y: 7.38, r: 0.3}
    - {x: 5.94, y: 2.01, r: 0.25}
    - {x: 7.97, y: 2.68, r: 0.33}
    - {x: 8.86, y: 7.98, r: 0.35}
    - {x: 8.69, y: 5.31, r: 0.49}
    - {x: 3.89, y: 2.33, r: 0.3}
    - {x: 1.52, y: 3.41, r: 0.46}
    - {x: 1.03, y: 6.42, r: 0.37}
    - {x: 3.53, y: 4.85, r: 0.5}
    - {x: 1.46, y: 8.8, r: 0.26}
    - {x: 7, y: 7.76, r: 0.26}
    - {x: 7.3, y: 3.93, r: 0.45}
    - {x: 7.88, y: 1.29, r: 0.58}
    - {x: 2.42, y: 1.63, r: 0.3}
    - {x: 6.51, y: 8.97, r: 0.31}
    - {x: 3.0, y: 3.05, r: 0.45}
    - {x: 5.2, y: 5.25, r: 0.5}
    - {x: 7.75, y: 7.6, r: 0.3}
planner: {name: rrt_star, iterations: 3000, time_budget: 5, seed: 1}
