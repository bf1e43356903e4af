# A narrow passage (route search, docs/route_planning.md): a wall across the map with one gap of 0.7 m, which the
# robot's disc (0.25 m) plus the clearance (0.02 m) leaves 0.16 m of play. Start and goal are on either side.
# Run: huygens plan examples/map_narrow.yaml -o out/map_narrow. Keys: docs/scenario.md.
robot:
  wheel_radius: 0.05     # R [m]
  track_width: 0.4       # l_A [m]
  footprint_radius: 0.25 # the disc that holds the robot [m]
limits:
  v_max: 0.2                        # [m/s]
  a_max: 0.2                        # [m/s^2]
  omega_max: 0.7853981633974483     # pi/4 [rad/s]
  alpha_max: 0.7853981633974483     # pi/4 [rad/s^2]
start: {x: 1, y: 3.2, theta_deg: -90}
goal: {x: 7, y: 0.8, theta_deg: 0}
map:
  bounds: [0, 0, 8, 4]
  clearance: 0.02
  obstacles:
    - [[3.8, 0], [4.2, 0], [4.2, 1.65], [3.8, 1.65]]     # wall, below the gap
    - [[3.8, 2.35], [4.2, 2.35], [4.2, 4], [3.8, 4]]     # wall, above the gap (gap: y from 1.65 to 2.35)
    - {x: 2.5, y: 2, r: 0.4}                              # a post in front of the gap
planner: {name: rrt_star, iterations: 3000, time_budget: 5, seed: 1}
