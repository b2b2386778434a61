format_version: 1
name: combustor
combustor:
  engine_axis: {point_mm: [0, 0, 0], direction: [1, 0, 0]}
  midline_radius_mm: 564
  annulus_height_mm: 100
  axial_depth_mm: 80
port:
  entry_mm: [0, 35.0141, 653.0008]
  direction: [0, 0, -1]
  diameter_mm: 16
  length_mm: 40
feed:
  tube_diameter_mm: 12.7
  travel_mm: 800
tool:
  nozzle_offset_mm: 30
  stand_off_mm: 20
  mass_g: 125
repair_patch:
  circumferential_offset_mm: -20
c_path:
  offset_mm: 25
  start_mm: 50
  ramp_mm: 200
obstacles: []
