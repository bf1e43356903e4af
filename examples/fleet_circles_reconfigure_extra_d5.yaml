# EXTRA (our variant, not the paper's values: those are fleet_circles_reconfigure.yaml, d = (-30, 0, 0)).
# Coordination paper, Section 6.2 (docs/fleet.md): three robots on concentric circles change formation on the fly,
# from in-line (aligned on a radius) to a triangle (wedge) with robot 1 at the apex, at t = 50 s. Reading of the
# extraction's garbled circles "x_d = (50 + 10i) .. sin(0.1 s), y_d = 10i cos(0.1 s) + 50": concentric circles about
# (0, 50) whose angle advances at one common rate per unit of s, so equal s means the same angle (in-line on a
# radius). Our radii: robot 1 (apex) on the middle circle (25 m), robots 2 and 3 inside (20 m) and outside (30 m);
# rate 1/25 rad per unit of s (s is arc length on the middle circle). Triangle: d = (5, 0, 0), so s_1 - s_2 and
# s_1 - s_3 go to 5 (robot 1 5 m ahead on its circle) and s_2 - s_3 stays 0, as in the paper's Fig. 4(b).
limits: {v_max: 4.0, a_max: 2.0, omega_max: 2.0, alpha_max: 4.0}
fleet:
  duration: 100
  sample_time: 0.01
  metrics_from: 80
  robots:
    - {start: {x: 1, y: 26, theta: 0}, path: {circle: {cx: 0, cy: 50, radius: 25, rate: 0.04, phase_deg: -90}}}
    - {start: {x: -2, y: 31, theta: 0}, path: {circle: {cx: 0, cy: 50, radius: 20, rate: 0.04, phase_deg: -90}}}
    - {start: {x: 0, y: 18, theta: 0.2}, path: {circle: {cx: 0, cy: 50, radius: 30, rate: 0.04, phase_deg: -90}}}
  graph: complete
  gains: {k1: 1.0, k2: 0.5, k3: 2.0, k_wheel: 10.0, k_xi: 1.0, k_cc: 0.5}
  leader: {theta: 1.5}
  formation:
    switch_duration: 5
    schedule:
      - {t: 0, offsets: [0, 0, 0]}
      - {t: 50, offsets: [5, 0, 0]}
