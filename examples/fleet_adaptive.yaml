# Coordination paper, Section 6.5 (docs/fleet.md): velocity recovery. The formation speed v_L(t) = w(t) theta with
# w(t) = sin t known to every robot and theta = 4 known only to robot 1 (the leader); robots 2 and 3 estimate it by
# the update law (19) from theta_hat = 0, on three parallel straight lines. w = sin t is persistently exciting, so
# theta_hat_i -> 4 and v^_L,i -> 4 sin t.
limits: {v_max: 6.0, a_max: 6.0, omega_max: 2.0, alpha_max: 6.0}
fleet:
  duration: 80
  sample_time: 0.01
  metrics_from: 40
  torque_limit: 40
  robots:
    - {start: {x: 0, y: 0, theta: 0}, path: {line: {y0: 0}}}
    - {start: {x: 0, y: 5, theta: 0}, path: {line: {y0: 5}}}
    - {start: {x: 0, y: 10, theta: 0}, path: {line: {y0: 10}}}
  graph: line
  gains: {k1: 1.0, k2: 0.5, k3: 2.0, k_wheel: 10.0, k_xi: 1.0, k_cc: 1.0, gamma: 1.0}
  leader: {theta: 4.0, w: {amplitude: 1.0, frequency: 1.0}, estimate: true, theta_hat0: 0.0}
