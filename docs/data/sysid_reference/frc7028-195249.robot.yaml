# SysId's published feedforward for ../shared/data/real/frc7028-2022-tank/sysid_data20220317-195249.json (as ../shared/data/real/*/README.md reports it;
# the gains only, no data). Used as --reference by scripts/real_logs (docs/real_logs.md). One value for both sides.
robot:
  wheel_radius: 0.0762  # unused: huygens identify takes r from the log's unitsPerRotation
  track_width: 0.6608
  dynamics:
    model: voltage
    kA_left: 0.29679
    kV_left: 2.4834
    kS_left: 0.70888
    kA_right: 0.29679
    kV_right: 2.4834
    kS_right: 0.70888
