# The extra-slender dual-stage continuum robot of Wang et al. (16 DoF, 13 sections, 29 cables).
# Values are the paper's (Table I, Sec. III) or the project's stated assumptions
# (docs/robot-file.md lists which is which; shared model-notes §4).
format_version: 1
name: aeroengine-16dof
summary: Dual-stage extra-slender continuum robot for in-situ aeroengine repair (Wang et al.)

# Gravity in the world frame W [m/s²].
gravity_m_s2: [0, 0, -9.81]
# The base disk {O_1,1} in W: R_X(α)·R_Y(β)·R_Z(γ). R_X(180°): the arm enters the engine
# through a port at the top of the casing and hangs along −Z; its bending plane is W's Y–Z plane.
base:
  position_mm: [0, 0, 0]
  rotation_deg: [180, 0, 0]
# The tool frame in the last disk's frame; its own mass (a payload is given per solve).
tool:
  position_mm: [0, 0, 0]
  rotation_deg: [0, 0, 0]
  mass_g: 0
# μ(ψ) = c0 + c1·ψ + c2·ψ², ψ the cable's turn angle at a hole, in psi_unit.
# Fitted by `slender experiment friction` from data/friction-test-i-synthetic.csv, a SYNTHETIC test-i
# data set (true law 0.12 + 0.004·ψ + 0.0002·ψ², ψ in °; see docs/experiments.md).
# Refit from measured data before trusting it: --write-robot writes a robot with the fit.
friction:
  psi_unit: deg
  mu_coefficients: [0.124102, 0.00352734, 0.000213522]

# Stage defaults; a section or cable entry may override any of these keys.
stages:
  body:
    joint: bevelled
    length_mm: 55
    joints: 8
    disk: {outer_diameter_mm: 12.7, inner_diameter_mm: 6.5, thickness_mm: 3.0, mass_g: 1.764625}  # 141.17 g / 80
    interlock_deg: {positive: 11.25, negative: 1.25}   # bevels II and I
    backbone: {youngs_modulus_gpa: 58, rod_diameter_mm: 0.6, rod_count: 2, rod_offset_mm: 3.7, material: NiTi}  # the rods bend over pitch − disk = 3.875 mm (notes §7)
    cable: {diameter_mm: 0.90, effective_modulus_gpa: 100, breaking_load_n: 560, rated_load_n: 185,
            pretension_n: 5, outside_length_mm: 300}
  tip:
    joint: twin_pivot
    length_mm: 55
    joints: 10
    disk: {outer_diameter_mm: 12.7, inner_diameter_mm: 6.5, thickness_mm: 3.0, mass_g: 1.733}  # 51.99 g / 30
    interlock_deg: {positive: 18, negative: 18}       # bevel III
    backbone: {youngs_modulus_gpa: 58, rod_diameter_mm: 0.6, rod_count: 2, rod_offset_mm: 3.7, material: NiTi}  # the rods bend over pitch − disk = 2.5 mm (notes §7)
    cable: {diameter_mm: 0.75, effective_modulus_gpa: 100, breaking_load_n: 400, rated_load_n: 130,
            pretension_n: 5, outside_length_mm: 300}

# Sections from the base: 10 body (1 DoF each), 3 tip (2 DoF each).
sections:
  - {stage: body}   # section 1
  - {stage: body}   # section 2
  - {stage: body}   # section 3
  - {stage: body}   # section 4
  - {stage: body}   # section 5
  - {stage: body}   # section 6
  - {stage: body}   # section 7
  - {stage: body}   # section 8
  - {stage: body}   # section 9
  - {stage: body}   # section 10
  - {stage: tip}    # section 11
  - {stage: tip}    # section 12
  - {stage: tip}    # section 13

# Each cable is anchored at the last disk of its section and runs through every disk before it.
cables:
  - {name: s1+, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: 90, diameter_mm: 1.0}}
  - {name: s1-, section: 1, hole: {pitch_radius_mm: 5.7, phase_deg: -90, diameter_mm: 1.0}}
  - {name: s2+, section: 2, hole: {pitch_radius_mm: 5.7, phase_deg: 72, diameter_mm: 1.0}}
  - {name: s2-, section: 2, hole: {pitch_radius_mm: 5.7, phase_deg: -72, diameter_mm: 1.0}}
  - {name: s3+, section: 3, hole: {pitch_radius_mm: 5.7, phase_deg: 108, diameter_mm: 1.0}}
  - {name: s3-, section: 3, hole: {pitch_radius_mm: 5.7, phase_deg: -108, diameter_mm: 1.0}}
  - {name: s4+, section: 4, hole: {pitch_radius_mm: 5.7, phase_deg: 54, diameter_mm: 1.0}}
  - {name: s4-, section: 4, hole: {pitch_radius_mm: 5.7, phase_deg: -54, diameter_mm: 1.0}}
  - {name: s5+, section: 5, hole: {pitch_radius_mm: 5.7, phase_deg: 126, diameter_mm: 1.0}}
  - {name: s5-, section: 5, hole: {pitch_radius_mm: 5.7, phase_deg: -126, diameter_mm: 1.0}}
  - {name: s6+, section: 6, hole: {pitch_radius_mm: 5.7, phase_deg: 36, diameter_mm: 1.0}}
  - {name: s6-, section: 6, hole: {pitch_radius_mm: 5.7, phase_deg: -36, diameter_mm: 1.0}}
  - {name: s7+, section: 7, hole: {pitch_radius_mm: 5.7, phase_deg: 144, diameter_mm: 1.0}}
  - {name: s7-, section: 7, hole: {pitch_radius_mm: 5.7, phase_deg: -144, diameter_mm: 1.0}}
  - {name: s8+, section: 8, hole: {pitch_radius_mm: 5.7, phase_deg: 18, diameter_mm: 1.0}}
  - {name: s8-, section: 8, hole: {pitch_radius_mm: 5.7, phase_deg: -18, diameter_mm: 1.0}}
  - {name: s9+, section: 9, hole: {pitch_radius_mm: 5.7, phase_deg: 162, diameter_mm: 1.0}}
  - {name: s9-, section: 9, hole: {pitch_radius_mm: 5.7, phase_deg: -162, diameter_mm: 1.0}}
  - {name: s10+, section: 10, hole: {pitch_radius_mm: 4.7, phase_deg: 80, diameter_mm: 1.0}}
  - {name: s10-, section: 10, hole: {pitch_radius_mm: 4.7, phase_deg: -80, diameter_mm: 1.0}}
  - {name: s11c0, section: 11, hole: {pitch_radius_mm: 4.7, phase_deg: 20, diameter_mm: 0.85}}
  - {name: s11c1, section: 11, hole: {pitch_radius_mm: 4.7, phase_deg: 140, diameter_mm: 0.85}}
  - {name: s11c2, section: 11, hole: {pitch_radius_mm: 4.7, phase_deg: 260, diameter_mm: 0.85}}
  - {name: s12c0, section: 12, hole: {pitch_radius_mm: 4.7, phase_deg: 60, diameter_mm: 0.85}}
  - {name: s12c1, section: 12, hole: {pitch_radius_mm: 4.7, phase_deg: 180, diameter_mm: 0.85}}
  - {name: s12c2, section: 12, hole: {pitch_radius_mm: 4.7, phase_deg: 300, diameter_mm: 0.85}}
  - {name: s13c0, section: 13, hole: {pitch_radius_mm: 4.7, phase_deg: 100, diameter_mm: 0.85}}
  - {name: s13c1, section: 13, hole: {pitch_radius_mm: 4.7, phase_deg: 220, diameter_mm: 0.85}}
  - {name: s13c2, section: 13, hole: {pitch_radius_mm: 4.7, phase_deg: 340, diameter_mm: 0.85}}
