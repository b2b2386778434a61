format_version: 1
name: obstacles
combustor:
  engine_axis: {point_mm: [0, 0, 0], direction: [1, 0, 0]}
  midline_radius_mm: 564
  annulus_height_mm: 100
  axial_depth_mm: 80
port: {entry_mm: [0, 35.0141, 653.0008], direction: [0, 0, -1], diameter_mm: 16, length_mm: 40}
feed: {tube_diameter_mm: 12.7, travel_mm: 800}
tool: {nozzle_offset_mm: 30, stand_off_mm: 20, mass_g: 125}
obstacles:
  - {name: probe, cylinder: {from_mm: [0, 0, 600], to_mm: [10, 0, 600], radius_mm: 3}}
  - {name: shield, plane: {point_mm: [0, 0, -700], normal: [0, 0, 1]}}
  - {name: bracket, box: {center_mm: [0, 500, 0], size_mm: [10, 20, 30], rotation_deg: [0, 45, 0]}}
