# The motor limits of the aeroengine arm's 29 units (slender control ... --motor-limits FILE;
# docs/safety.md). A key left out keeps its default: the rated load from the robot file, the floor
# at 20 % of the cable's pretension, the drive's 30 mm/s and 2 m/s².
format_version: 1
defaults:
  max_speed_mm_s: 30
  max_acceleration_m_s2: 2
  following_error_mm: 0.5
cables:
  s1+: {rated_load_n: 185, tension_floor_n: 1}
  s1-: {rated_load_n: 185, tension_floor_n: 1}
