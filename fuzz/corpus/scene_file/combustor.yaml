# The task scene of model-notes §6: an annular combustor around the engine axis (world X), a
# borescope port at the top of the engine, the feed stage, the flame-spray tool. docs/scene-file.md.
format_version: 1
name: combustor
combustor:
  engine_axis: {point_mm: [0, 0, 0], direction: [1, 0, 0]}
  midline_radius_mm: 564      # R_m, the model radius of test iii
  annulus_height_mm: 100      # liners at R_m ± 50 mm
  axial_depth_mm: 80          # axial walls at X = ±40 mm
# Straight channel ø16 mm, 40 mm long, through the casing and the outer liner; its axis vertical
# and offset r_c = 55 mm/(π/2) = 35.0141 mm towards +Y, so that the c-turn ends on the mid-line.
# The entry is 40 mm above where the axis pierces the outer liner (sqrt(614² − r_c²) = 613.0008 mm).
port:
  entry_mm: [0, 35.0141, 653.0008]
  direction: [0, 0, -1]
  diameter_mm: 16
  length_mm: 40
# The rigid feed tube (its end is the arm's base) and the stage's travel along the port axis.
feed:
  tube_diameter_mm: 12.7
  travel_mm: 800
tool:
  nozzle_offset_mm: 30        # nozzle ahead of the tool frame along its z
  stand_off_mm: 20            # nozzle to liner
  mass_g: 125                 # flame-spray unit, carried as the payload
# Where the default 40 mm x 40 mm repair patch lies. Model-notes §6 centre it radially outward of the
# tool at full insertion, but the tip sections cannot face the liner there (docs/planning.md): the
# centre is moved this arc along the outer liner, back towards the port, onto the strip they can.
repair_patch:
  circumferential_offset_mm: -20
# The C offset outwards against the tool's sag (docs/planning.md, "The C offset against the tool's
# sag"): model-notes §6 puts it on the mid-line, where the 125 g tool's loaded arm sags 30–60 mm
# into the inner liner; 25 mm out, ramped in over 200 mm of arc from 50 mm after the c-turn, the
# loaded arm stays clear of both liners over the whole insertion.
c_path:
  offset_mm: 25
  start_mm: 50
  ramp_mm: 200
obstacles: []
