# FRC 7028's 2022 tank drive (4 x Falcon 500, 11.25:1) as a voltage model: the kS/kV/kA the team published with its
# WPILib SysId data (../shared/data/real/frc7028-2022-tank/README.md, the 2022-03-17 data of commit 1930fbd
# "Characterized": kS = 0.70888 V, kV = 2.4834 V s/m, kA = 0.29679 V s^2/m; TRACK_WIDTH_METERS 0.6608 m from the
# angular file 195858; wheel circumference 19.5 in = 0.4953 m, r = 0.0788 m). Both sides share the team's one fit.
# The log itself is not copied. voltage_limit: the 12 V battery.
robot:
  wheel_radius: 0.0788
  track_width: 0.6608
  dynamics:
    model: voltage
    kA_left: 0.29679
    kV_left: 2.4834
    kS_left: 0.70888
    kA_right: 0.29679
    kV_right: 2.4834
    kS_right: 0.70888
    voltage_limit: 12
