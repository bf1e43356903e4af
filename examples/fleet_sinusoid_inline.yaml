# Coordination paper, Section 6.1 (docs/fleet.md): three robots keep an in-line formation (aligned along a common
# vertical line: x_1 = x_2 = x_3) on sinusoidal paths x_di = s, y_di = 10 sin(0.1 s) + 10 (i - 1) at the common
# speed v_L = 2 m/s. Reading of the extraction's "y_di = 10i sin(0.1 s_i)": the paths are offset by 10 m from each
# other (amplitudes 10, 20, 30 would make the paths cross at every zero of the sine, where in-line robots collide).
# Robots start at rest, off their paths, each target at the s nearest its robot (s0 = x), so the targets must first
# come into line; graph 1-2-3.
limits: {v_max: 4.0, a_max: 2.0, omega_max: 2.0, alpha_max: 4.0}
fleet:
  duration: 100
  sample_time: 0.01
  metrics_from: 50
  robots:
    - {start: {x: -4, y: -3, theta: 0.3}, s0: -4, path: {sinusoid: {amplitude: 10, wavenumber: 0.1, y0: 0}}}
    - {start: {x: -2, y: 12, theta: -0.2}, s0: -2, path: {sinusoid: {amplitude: 10, wavenumber: 0.1, y0: 10}}}
    - {start: {x: -6, y: 17, theta: 0.0}, s0: -6, path: {sinusoid: {amplitude: 10, wavenumber: 0.1, y0: 20}}}
  graph: line
  gains: {k1: 1.0, k2: 0.5, k3: 2.0, k_wheel: 10.0, k_xi: 1.0, k_cc: 0.5}
  leader: {theta: 2.0}
