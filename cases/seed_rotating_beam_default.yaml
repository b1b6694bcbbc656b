# The seed paper's validation beam (Table 1; section IV, Figs. 3-7) at rotorsim's DEFAULT discretization and
# integrator: no `elements`, `order` or `integrator` key, so the blade is 3 elements of order 4 and the transient
# integrator ESDIRK3 (docs/theory.md, "Default discretization and integrator"): over 0-1 s the tip is within
# 0.2 mm of the converged solution, against 10.9 mm for the seed's settings (cases/seed_rotating_beam.yaml).
# ASSUMED (the paper omits them): length L = 1 m, spin rate 10 rad/s, dt = 1e-3 s, 0-2 s
# (the values the project's issue fixes). The paper's DYMORE comparison used the same time step.
schema_version: 1
name: seed_rotating_beam_default
analysis:
  type: transient
  dt_s: 1.0e-3
  t_end_s: 2.0
  newton: {tol: 1.0e-10, max_iter: 25}
  initial_state: steady          # steady centrifugal state at t = 0, then the load starts
rotor:
  blades: 1
  omega_rad_s: 10.0
  root: {type: clamped}
  blade:
    root_radius_m: 0.0
    length_m: 1.0
    sections:
      - r_m: 0.0
        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]   # K11..K66 (Table 1)
        mass_per_length_kg_m: 0.2
        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]                        # I44, I55, I66 (Table 1)
      - r_m: 1.0
        stiffness_diag: [1.0e6, 1.0e20, 1.0e20, 50.0, 50.0, 1000.0]
        mass_per_length_kg_m: 0.2
        inertia_diag: [1.0e-4, 1.0e-6, 1.0e-4]
loads:
  - at: tip
    frame: a
    force_N: [0.0, 0.0, 50.0]
    time_function: {type: sine, omega_rad_s: 20.0, phase_deg: 0.0}
output:
  every: 1
