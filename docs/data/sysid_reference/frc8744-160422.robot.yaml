# SysId's published feedforward for ../shared/data/real/frc8744-2023-tank/sysid_data20231028-160422.json (as ../shared/data/real/*/README.md reports it;
# the gains only, no data). Used as --reference by scripts/real_logs (docs/real_logs.md). One value for both sides.
robot:
  wheel_radius: 0.0762  # unused: huygens identify takes r from the log's unitsPerRotation
  track_width: 0.4699
  dynamics:
    model: voltage
    kA_left: 0.13958
    kV_left: 1.0835
    kS_left: 0.10884
    kA_right: 0.13958
    kV_right: 1.0835
    kS_right: 0.10884
