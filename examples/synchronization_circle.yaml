# The simulation of Nijmeijer & Rodriguez-Angeles, "Control synchronization of differential mobile robots"
# (../shared/papers/README.md §2; docs/synchronization.md): r_w = 0.04 m, 2R = 0.29 m, H1 = 0.50, H2 = 0.52 kg m^2,
# plant H phi'' = tau (22), a clockwise circle of radius 2 m driven by s(t) = r_w (0.3571 t^2 - 0.0119 t^3), which
# comes to rest at t = 20.006 s after s = 1.905 m (0.953 rad of the arc), initial wheel errors e(0) = (0.2, 0.1) rad
# with the body at the reference's start pose, gains K_p = 1000, K_d = 100, beta = 500, mu1 = 20, mu2 = 500.
# The nominal reference is the paper's printed law (17), phi_r = phi_d + beta int eps (the beta form "extraction"):
# this run is the reproduction of Fig. 3. On this clockwise circle it converges; on counter-clockwise turns it
# diverges and on straight lines it leaves a common offset, which our correction, the form "coupling_weighted"
# (phi_r = phi_d - beta c_i int eps), removes (docs/synchronization.md).
# Run: huygens track examples/synchronization_circle.yaml -o OUTDIR (docs/cli.md; keys in docs/scenario.md).
# The controller's model H_i, C_i is robot.dynamics (H_left, H_right, viscous_*); coulomb_* is plant friction that
# the controller does not model.
robot:
  wheel_radius: 0.04
  track_width: 0.29
  encoder: {counts_per_rev: 0}   # 0: exact angles, as in the paper
  dynamics:
    model: wheels
    H_left: 0.50       # kg m^2
    H_right: 0.52
    viscous_left: 0.0  # N m s
    viscous_right: 0.0
    coulomb_left: 0.0  # N m
    coulomb_right: 0.0
    # torque_limit omitted: the paper's torques are not clipped (peak about 4141 N m at t = 0)
limits: {v_max: 0.2, a_max: 0.2, omega_max: 1.0, alpha_max: 1.0}   # the time law ignores them (peak v 0.143 m/s)
start: {x: 0, y: 0, theta: 0}
transitions: stop
path:
  - arc: {radius: 2.0, angle: -1.0}   # the time law stops at 0.953 rad
reference:
  time_law:
    coefficients: [0.0, 0.0, 0.014284, -0.000476]   # s(t) = sum_k c_k t^k [m]: r_w * (0, 0, 0.3571, -0.0119)
    # duration omitted: the first rest point t > 0 of s(t), 20.006 s
tracking:
  controller: synchronization
  sample_time: 0.001
  settle_time: 2.0
  initial_wheel_error: {left: 0.2, right: 0.1}
  gains:
    synchronization:
      beta_form: extraction   # the paper's (17); coupling_weighted: our correction
      k_p: 1000   # both wheels; left: {...} / right: {...} override per wheel
      k_d: 100
      beta: 500
      mu1: 20
      mu2: 500
