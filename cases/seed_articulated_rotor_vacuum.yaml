# The seed's small-scale articulated rotor rotating in vacuum (section V.A, Table 2: R = 1.129 m, 4 blades,
# Omega = 199.38 rad/s, collective 1.30 deg), with its control system: rigid pitch horn, elastic pitch link,
# rigid rotating swashplate (seed section III).
# The paper publishes nothing else of the rotor. ASSUMED, representative of a Mach-scaled articulated model
# rotor of this size (tip speed 225 m/s):
#   - coincident flap and lag hinges at 0.06 m (e = 5.3% R, typical of articulated model rotors 4-6%), pitch
#     bearing just outboard at 0.07 m, elastic blade from 0.08 m to the tip;
#   - uniform blade: 0.40 kg/m (0.42 kg per blade), EA = 3e6 N, EI_flap = 20 N m^2, EI_lag = 400 N m^2,
#     GJ = 60 N m^2 (first torsion about 7.6/rev; the model has no structural damping, and a softer blade
#     (GJ = 15, 3.8/rev) keeps an undamped torsion oscillation that never lets a forward-flight march become
#     periodic), shear rigid; sectional inertias about the reference axis
#     i22 = 3.6e-6 kg m (thickness), i33 = 5.4e-5 kg m (chord 0.06 m), i11 = i22 + i33;
#   - lag damper 5.0 N m s/rad (about 27% critical on the 0.29/rev lag mode, typical of articulated rotors,
#     which need lag damping against ground resonance), no hinge springs;
#   - pitch horn 0.03 m toward the leading edge; link lower end 0.10 m below the horn point at zero controls;
#     link stiffness 2e5 N/m (rigid-blade feathering frequency about 8.6/rev), link damping 0. The beam model
#     has no structural damping, so in vacuum the coupled torsion-feathering mode (about 6/rev) is undamped;
#     the aerodynamic cases turn on the quasi-steady pitch-rate airloads (rotor.aero.pitch_rate_terms), which
#     damp it by about 8% critical in hover (without them it decays by 3% per revolution and rings for
#     hundreds of revolutions after any change of the controls);
#   - 10 elements (as the seed), 360 steps per revolution, 2 revolutions from the steady state.
schema_version: 1
name: seed_articulated_rotor_vacuum
analysis:
  type: transient
  integrator: bdf2               # the seed's integrator (the default for a transient without airloads is esdirk3)
  steps_per_rev: 360
  revolutions: 2
  initial_state: steady
rotor:
  blades: 4
  radius_m: 1.129
  omega_rad_s: 199.38
  root:
    type: articulated
    precone_deg: 0.0
    hinges:
      - {type: flap, radius_m: 0.06}
      - {type: lag, radius_m: 0.06, damper_Nms_per_rad: 5.0}
      - {type: pitch, radius_m: 0.07}
  control:
    pitch_horn: {attach_m: [0.0, 0.03, 0.0]}
    pitch_link: {stiffness_N_m: 2.0e5, damping_Ns_m: 0.0, lower_end_m: [0.07, 0.03, -0.10]}
    swashplate: {phase_deg: 0.0}
    controls: {collective_deg: 1.30, cyclic_cos_deg: 0.0, cyclic_sin_deg: 0.0}
  blade:
    root_radius_m: 0.08
    elements: 10
    sections:
      - r_m: 0.08
        stiffness_diag: [3.0e6, 1.0e20, 1.0e20, 60.0, 20.0, 400.0]
        mass_per_length_kg_m: 0.40
        inertia_diag: [5.76e-5, 3.6e-6, 5.4e-5]
output:
  every: 5
