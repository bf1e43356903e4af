# Coordination paper, Section 6.4 (docs/fleet.md): three robots in line on parallel straight lines, with a
# communication delay tau on the exchanged s_j (each robot uses its own s_i undelayed). The paper: still works up to
# about 0.5 s, fails beyond. Sweep it with `huygens fleet examples/fleet_delay.yaml -o OUT --delay TAU`. With these
# gains (k_xi = 0.5, k_cc = 1, complete graph) the linear analysis of docs/fleet.md predicts instability beyond
# tau* = 0.581 s; the default tau here (0.3 s) is stable.
limits: {v_max: 4.0, a_max: 2.0, omega_max: 2.0, alpha_max: 4.0}
fleet:
  duration: 120
  sample_time: 0.01
  metrics_from: 60
  robots:
    - {start: {x: 0, y: 0, theta: 0}, s0: 0, path: {line: {y0: 0}}}
    - {start: {x: 6, y: 5, theta: 0}, s0: 6, path: {line: {y0: 5}}}
    - {start: {x: -6, y: 10, theta: 0}, s0: -6, path: {line: {y0: 10}}}
  graph: complete
  gains: {k1: 1.0, k2: 0.5, k3: 2.0, k_wheel: 10.0, k_xi: 0.5, k_cc: 1.0}
  leader: {theta: 1.0}
  communication: {delay: 0.3}
  divergence: {position: 30, coordination: 30}
