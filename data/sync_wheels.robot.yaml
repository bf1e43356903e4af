# The synchronization paper's wheel robot (H1 = 0.50, H2 = 0.52 kg m^2) with the friction our tests state
# (model/wheel_dynamics.hpp synchronization_wheels()); the geometry is the scenario default (not in the paper).
robot:
  wheel_radius: 0.05
  track_width: 0.4
  dynamics:
    model: wheels
    H_left: 0.5
    viscous_left: 0.05
    coulomb_left: 0.1
    H_right: 0.52
    viscous_right: 0.06
    coulomb_right: 0.12
