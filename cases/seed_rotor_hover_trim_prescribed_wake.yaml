# The seed's small-scale articulated rotor in hover (section V.B) trimmed to C_T/sigma = 0.066 with the
# collective, with a PRESCRIBED VORTEX WAKE in place of cases/seed_rotor_hover_trim.yaml's uniform inflow
# (structure, control system and airfoil ASSUMED there). The seed's hover used a free wake (pitch-link mean
# -859 N; CAMRAD II -745 N): cases/seed_rotor_hover_trim_free_wake.yaml is that one.
# Wake (docs/wakes.md): bound vortices and a 30 deg near-wake lattice from the lifting line, then per blade a
# rolled-up tip vortex (the peak bound circulation) on Landgrebe's contraction and descent and a 4-trailer
# inboard sheet; 3 turns at 10 deg plus a 12-turn closure. Tip loss is off (the wake models it).
# Outputs of the trimmed revolution: pitch_link.csv (mean and half peak-to-peak in run.yaml), stations.csv,
# harmonics.csv, trim.csv, wake.csv and wake.vtk.
schema_version: 1
name: seed_rotor_hover_trim_prescribed_wake
analysis:
  type: trim
  steps_per_rev: 360
  initial_state: steady
flight: {air_density_kg_m3: 1.225, speed_of_sound_m_s: 340.3, advance_ratio: 0.0, shaft_angle_deg: 0.0}
rotor:
  blades: 4
  radius_m: 1.129
  omega_rad_s: 199.38
  root:
    type: articulated
    hinges:
      - {type: flap, radius_m: 0.06}
      - {type: lag, radius_m: 0.06, damper_Nms_per_rad: 5.0}
      - {type: pitch, radius_m: 0.07}
  control:
    pitch_horn: {attach_m: [-0.01, 0.008, 0.0]}
    pitch_link: {stiffness_N_m: 1.0e7, damping_Ns_m: 0.0, lower_end_m: [0.06, 0.008, -0.10]}
    swashplate: {phase_deg: 0.0}
    controls: {collective_deg: 6.0, cyclic_cos_deg: 0.0, cyclic_sin_deg: 0.0}
  aero:
    chord_m: 0.086
    airfoil: {linear: {cl_alpha_per_rad: 5.73, alpha0_deg: 0.0, cd0: 0.01, cm0: -0.03}}
    aero_centre_offset_m: -0.0043
    root_cutout_m: 0.2
    tip_loss: none
    pitch_rate_terms: true
  inflow: {model: prescribed_wake, wake: {dzeta_deg: 10, turns: 3, near_wake_deg: 30}}
  blade:
    root_radius_m: 0.08
    elements: 10
    sections:
      - r_m: 0.08
        stiffness_diag: [3.0e6, 1.0e20, 1.0e20, 150.0, 20.0, 400.0]
        mass_per_length_kg_m: 0.40
        inertia_diag: [1.90e-4, 3.6e-6, 1.86e-4]
        cg_offset_m: [0.0017, 0.0]
output:
  stations_r_over_R: [0.7]
  every: 10
trim:
  targets: {CT_over_sigma: 0.066}
  controls: [collective]
  tol: {CT_over_sigma: 1.0e-5}
  max_iter: 20
