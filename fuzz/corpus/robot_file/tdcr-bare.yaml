format_version: 1
name: tdcr-two-segment
summary: Classic two-segment TDCR benchmark (continuous backbone, spacer disks)
gravity_m_s2: [0, 0, 0]
base: {position_mm: [0, 0, 0], rotation_deg: [0, 0, 0]}
tool: {position_mm: [0, 0, 0], rotation_deg: [0, 0, 0], mass_g: 0}
friction: {psi_unit: deg, mu_coefficients: [0, 0, 0]}
stages:
  segment:
    joint: continuous
    length_mm: 200
    joints: 10
    disk: {outer_diameter_mm: 24, inner_diameter_mm: 0, thickness_mm: 1.0, mass_g: 0}
    backbone: {youngs_modulus_gpa: 54, rod_diameter_mm: 1.4, rod_count: 1, rod_offset_mm: 0, material: NiTi}
    cable: {diameter_mm: 0.5, axial_stiffness_n: 20000, breaking_load_n: 100, rated_load_n: 40,
            pretension_n: 0, outside_length_mm: 0}
sections:
  - {stage: segment}
  - {stage: segment}
cables:
  - {name: seg1t0, section: 1, hole: {pitch_radius_mm: 10, phase_deg: 90, diameter_mm: 1.0}}
  - {name: seg1t1, section: 1, hole: {pitch_radius_mm: 10, phase_deg: -30, diameter_mm: 1.0}}
  - {name: seg1t2, section: 1, hole: {pitch_radius_mm: 10, phase_deg: 210, diameter_mm: 1.0}}
  - {name: seg2t0, section: 2, hole: {pitch_radius_mm: 10, phase_deg: 90, diameter_mm: 1.0}}
  - {name: seg2t1, section: 2, hole: {pitch_radius_mm: 10, phase_deg: -30, diameter_mm: 1.0}}
  - {name: seg2t2, section: 2, hole: {pitch_radius_mm: 10, phase_deg: 210, diameter_mm: 1.0}}
