# The coordination paper's Table 1 robot, eq. (1) (model/wheel_dynamics.hpp table1_unicycle()): r = 0.15 m,
# b = 0.75 m (track 1.5 m); m11, m12, c from Table 1's inertias; d11, d22 ours (lost in the extraction);
# friction a1, b1, a2, b2 from the paper's Section 6.
robot:
  wheel_radius: 0.15
  track_width: 1.5
  dynamics:
    model: unicycle
    m11: 0.37955
    m12: -0.01455
    c: 0.135
    d11: 0.2
    d22: 0.22
    a1: 0.05
    b1: 0.01
    a2: 0.25
    b2: 0.3
