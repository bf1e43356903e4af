# An office-like floor (route search, docs/route_planning.md): two rooms and a corridor joined by doorways, desks
# as boxes, two pillars. Run: huygens plan examples/map_office.yaml -o out/map_office. Keys: docs/scenario.md.
robot:
  wheel_radius: 0.05     # R [m]
  track_width: 0.4       # l_A [m]
  footprint_radius: 0.25 # the disc that holds the robot [m]
limits:
  v_max: 0.2                        # [m/s]
  a_max: 0.2                        # [m/s^2]
  omega_max: 0.7853981633974483     # pi/4 [rad/s]
  alpha_max: 0.7853981633974483     # pi/4 [rad/s^2]
start: {x: 1, y: 1, theta_deg: 0}
goal: {x: 10.5, y: 6.5, theta_deg: 90}
map:
  bounds: [0, 0, 12, 8]     # [x_min, y_min, x_max, y_max] [m]
  clearance: 0.05           # kept beyond the footprint [m]
  obstacles:
    - [[0, 3.9], [4, 3.9], [4, 4.1], [0, 4.1]]            # wall, doorway from x = 4 to 5.2
    - [[5.2, 3.9], [9, 3.9], [9, 4.1], [5.2, 4.1]]        # wall, open beyond x = 9
    - [[7.9, 0], [8.1, 0], [8.1, 2.8], [7.9, 2.8]]        # wall of the lower-right room, doorway above y = 2.8
    - [[5.9, 5.2], [6.1, 5.2], [6.1, 8], [5.9, 8]]        # wall between the upper rooms
    - [[2, 1.5], [3, 1.5], [3, 2.3], [2, 2.3]]            # desk
    - [[5, 0.8], [6, 0.8], [6, 2], [5, 2]]                # desk
    - [[7.5, 5], [9.5, 5], [9.5, 5.8], [7.5, 5.8]]        # meeting table
    - {x: 10, y: 2, r: 0.3}                               # pillar
    - {x: 3, y: 6, r: 0.35}                               # pillar
planner: {name: rrt_star, iterations: 3000, time_budget: 5, seed: 1}
