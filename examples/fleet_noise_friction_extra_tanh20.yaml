# EXTRA (our variant, not the paper's values: those are fleet_noise_friction.yaml, amplitude 60, d = (-2.5, 1.5, -2.5)).
# Coordination paper, Section 6.3 (docs/fleet.md): three robots in a triangle formation on "hyperbolic" (tanh)
# paths x_di = s, y_di = 20 tanh(0.1 s) + 10 (i - 1), with Gaussian noise of variance 0.2 m^2 on the measured
# positions (x and y) and the plant's body friction a1 = 0.05 N, a2 = 0.25 N m, b1 = 0.01 N s/m, b2 = 0.3 N m s
# that the controllers do not model. Reading: the extraction's 60 tanh(0.1 s) (and a switch to circles after 30 s)
# is replaced by a gentler single tanh path of amplitude 20 m; the triangle is robot 1 ahead by 5 along its path.
limits: {v_max: 4.0, a_max: 2.0, omega_max: 2.0, alpha_max: 4.0}
fleet:
  duration: 100
  sample_time: 0.01
  metrics_from: 50
  robots:
    - {start: {x: -3, y: -4, theta: 0.5}, s0: 2, path: {tanh: {amplitude: 20, wavenumber: 0.1, y0: 0}}}
    - {start: {x: 0, y: 13, theta: 0}, path: {tanh: {amplitude: 20, wavenumber: 0.1, y0: 10}}}
    - {start: {x: -1, y: 18, theta: -0.3}, path: {tanh: {amplitude: 20, wavenumber: 0.1, y0: 20}}}
  graph: line
  gains: {k1: 1.0, k2: 0.5, k3: 2.0, k_wheel: 10.0, k_xi: 1.0, k_cc: 0.5}
  leader: {theta: 2.0}
  formation:
    schedule:
      - {t: 0, offsets: [5, 0, 0]}
  noise: {position_variance: 0.2, seed: 7}
  friction: {a1: 0.05, b1: 0.01, a2: 0.25, b2: 0.3}
