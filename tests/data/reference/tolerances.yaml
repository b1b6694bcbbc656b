# Tolerances of the regression comparison (tests/regression/compare/compare_outputs.cpp; README.md here).
#
# A numeric cell passes when |output - reference| <= abs + rel * scale, where scale is the largest |reference
# value| of its scale group: by default its own column over all rows of the file; `scale_columns` puts the
# components of one vector (u1..u3, F1..F3, ...) in one group, so that a component that vanishes by symmetry
# (in-plane hub force in hover, ~1e-11 N of cancellation round-off beside a 1000 N thrust) is judged against
# the vector's size, not against its own round-off; `scale_by` gives each value of those key columns its own
# scale (harmonics: per quantity); `scale_rows` groups rows by patterns on the first key column (run scalars).
# Text cells (status, kind, quantity names) must be equal.
#
# Layers, later wins: default; files.<pattern> (document order); cases.<case>; cases.<case>.files.<pattern>.
# In each layer: its own rel/abs/skip, then columns.<pattern>, then rows.<pattern> (on the first key column's
# text). Patterns: * and ?. `keys` name the columns that identify a row (numeric keys match to 1e-9 relative);
# without keys rows are compared in order. Every key is checked: a typo is an error, not a silent default.
#
# The redesign of the core aims at bit-identical outputs, so the default is tight: 1e-9 of the scale (the
# files carry 12 significant digits, so a last-digit change passes, anything the physics would notice fails).

default:
  rel: 1.0e-9
  abs: 1.0e-15  # floor for quantities that vanish exactly (static in-plane cases: u2 = twist = 0)

files:
  tip.csv:
    keys: [time_s, blade]
    scale_columns: {u: ["u?_m", flap_m, lag_m], rot: ["rot?"]}
  root_loads.csv:
    keys: [time_s, blade]
    scale_columns: {F: ["F?_N"], M: ["M?_Nm"]}
  span.csv:
    keys: [time_s, blade, element, r_m]  # r_m: the Gauss point (order > 1 has several per element)
    scale_columns: {u: ["u?_m"], rot: ["rot?"], F: ["F?_N"], M: ["M?_Nm"]}
  stations.csv:
    keys: [time_s, blade, r_over_R]
    scale_columns: {u: ["u?_m", flap_m, lag_m], F: ["F?_N"], M: ["M?_Nm"]}
  hub_loads.csv:
    keys: [time_s]
    # rotating-frame F1..F3 and fixed-frame Fx..Fz are the same force
    scale_columns: {F: ["F*_N"], M: ["M*_Nm"]}
  swashplate.csv:
    keys: [time_s]
    scale_columns: {F: ["F*_N"], M: ["M*_Nm"]}
  hinges.csv:
    keys: [time_s, blade]
    scale_columns: {angle: ["*_deg"], moment: ["*_moment_Nm"]}
  pitch_link.csv:
    keys: [time_s, blade]
  airloads.csv:
    keys: [time_s, blade, r_m]
    scale_columns: {force: [lift_N_m, drag_N_m], coefficient: [cl, cd, cm]}
    columns:
      # the moment is the pitch-rate term only (cm0 = 0): in hover it is round-off of a vanishing pitch rate
      # (~1e-6 N m/m, changed by 1e-13 by a round-off change); 1e-12 N m/m is 1e-13 of lift x chord
      moment_Nm_m: {abs: 1.0e-12}
  rotor.csv:
    keys: [time_s]
    # C_L roll and C_M pitch vanish in hover (round-off ~1e-18): judged against C_T, the same normalisation
    scale_columns: {coefficient: [CT, CL_roll, CM_pitch], power: [power_W, sectional_power_W]}
  inflow.csv:
    keys: [time_s]
  revolutions.csv:
    keys: [revolution]
    # β1c, β1s vanish in hover (round-off ~1e-15 deg): judged against β0
    scale_columns: {beta: ["beta_*_deg"]}
  trim.csv:
    keys: [iteration]
    scale_columns:
      controls: [collective_deg, "cyclic_*_deg", height_m, "tilt_*_deg"]
      beta: ["beta_*_deg", "target_beta_*"]
      CT: [CT_over_sigma, target_CT_over_sigma]
  harmonics.csv:
    keys: [quantity, blade, n]
    # a quantity's coefficients are judged against the largest of its mean and amplitudes (over its blades):
    # the harmonics of a constant (hover) quantity are round-off of the size of the mean's
    scale_by: [quantity]
    # ... and the components of one vector share the vector's scale, as in the per-step files above
    scale_rows:
      tip.u: ["tip.u?_m", tip.flap_m, tip.lag_m]
      tip.rot: ["tip.rot?"]
      root_loads.F: ["root_loads.F?_N"]
      root_loads.M: ["root_loads.M?_Nm"]
      span.u: ["span.u?_m@*"]
      span.rot: ["span.rot?@*"]
      span.F: ["span.F?_N@*"]
      span.M: ["span.M?_Nm@*"]
      stations.u: ["stations.u?_m@*", "stations.flap_m@*", "stations.lag_m@*"]
      stations.F: ["stations.F?_N@*"]
      stations.M: ["stations.M?_Nm@*"]
      hub_loads.F: ["hub_loads.F*_N"]
      hub_loads.M: ["hub_loads.M*_Nm"]
      swashplate.F: ["swashplate.F*_N"]
      swashplate.M: ["swashplate.M*_Nm"]
      hinges.angle: ["hinges.*_deg"]
      hinges.moment: ["hinges.*_moment_Nm"]
      airloads.force: ["airloads.lift_N_m@*", "airloads.drag_N_m@*"]
      airloads.coefficient: ["airloads.cl@*", "airloads.cd@*", "airloads.cm@*"]
      rotor.coefficient: [rotor.CT, rotor.CL_roll, rotor.CM_pitch]
      rotor.power: [rotor.power_W, rotor.sectional_power_W]
    scale_columns: {coefficient: [cos, sin, amplitude]}
    rows:
      "airloads.moment_Nm_m@*": {abs: 1.0e-12}  # as in airloads.csv
    columns:
      # atan2(sin, cos): cos and sin are compared; the phase of a harmonic whose amplitude is round-off
      # (every n > 0 in hover) is arbitrary, and ±180 deg wraps
      phase_deg: {skip: true}
  modes.csv:
    keys: [mode]
    scale_columns: {frequency: ["*frequency_hz", frequency_per_rev], eigenvalue: [real_1_s, imag_rad_s]}
    # eigenvalues of the dense reduced pencil: round-off changes moved them by up to 1.4e-10 of the largest
    rel: 1.0e-8
    columns:
      # ζ = -Re s/|s| is a ratio (scale 1); the undamped beam's exact ζ is 0 and the eigen-solver's round-off
      # gives |ζ| up to 4e-10 (fan plot at Ω = 0), moved by up to 5e-10 by a round-off change
      damping_ratio: {abs: 1.0e-8}
  floquet.csv:
    keys: [mode]
    scale_columns: {frequency: ["*frequency_hz", "*frequency_per_rev"], exponent: [real_1_s, imag_rad_s],
                    multiplier: [multiplier_re, multiplier_im, multiplier_abs]}
    # the monodromy products are central differences of marches converged to Newton's 1e-10 with ε = 1e-4:
    # a round-off change that moves one Newton iteration count moves a product by ~tol/ε = 1e-6 of its size;
    # modes of a degenerate cluster (identical blades) swap order within 1e-7 of |s|
    rel: 1.0e-5
    columns:
      damping_ratio: {abs: 1.0e-5}
      ritz_residual: {skip: true}    # the Arnoldi residual of an accepted pair: below floquet.tol, its value noise
  fan_plot.csv:
    keys: [omega_rad_s, mode]
    scale_columns: {frequency: ["*frequency_hz", frequency_per_rev], eigenvalue: [real_1_s, imag_rad_s]}
    rel: 1.0e-8                      # as modes.csv
    columns:
      damping_ratio: {abs: 1.0e-8}   # as modes.csv
  mode_shapes.csv:
    keys: [mode, element, r_m]
    # a shape is one vector: its displacements and rotations are judged against its largest entry
    scale_by: [mode]
    scale_columns: {shape: ["u?_m", "rot?"]}
    # written with 9 significant digits (a last-digit change is up to 1e-8 of an entry); the eigenvectors of
    # close modes mix as 1/gap: a round-off change moved them by up to 7.5e-9 of the shape (modes 11 and 12
    # of the fan-plot blade, 19.75 and 19.85 Hz)
    rel: 1.0e-7
  airfoil_used.csv:
    keys: []  # the table as written, row by row (a C81 table repeats alpha for each Mach number)
  run_scalars.csv:
    keys: [key]
    # each scalar is judged against itself, except the groups below (a component that vanishes by symmetry
    # against the group's largest member)
    scale_by: [key]
    scale_rows:
      CT_over_sigma: ["periodic.CT_over_sigma", "trim.targets.CT_over_sigma.*"]
      beta: ["periodic.beta_*_deg", "trim.targets.beta_*.*"]
      pitch_link_force: ["periodic.pitch_link_force_N.mean", "periodic.pitch_link_force_N.half_peak_to_peak"]
      hub_force: ["periodic.hub_loads_fixed_frame_N_per_rev.F*"]
      hub_moment: ["periodic.hub_loads_fixed_frame_N_per_rev.M*"]
      controls: ["trim.controls.*"]
      jacobian: ["trim.jacobian*"]
    rows:
      # the in-plane N/rev hub loads of an axisymmetric rotor (hover) are the round-off of a 4-blade sum of
      # ~1e4 N root forces (~1e-13..1e-11 N, ~1e-16..1e-14 N m): floors far below any real N/rev load
      "periodic.hub_loads_fixed_frame_N_per_rev.F*": {abs: 1.0e-9}
      "periodic.hub_loads_fixed_frame_N_per_rev.M*": {abs: 1.0e-10}
    # What --extract-scalars writes into run_scalars.csv (scripts/update_reference_outputs.sh): results, not
    # wall times, timings, iteration or revolution counts, convergence histories (last_change), or input
    # echoes; these change legitimately when the core changes or are checked elsewhere.
    extract:
      include: [status, reason, "periodic.*", "trim.*"]
      exclude:
        - "periodic.revolutions"
        - "periodic.steps_per_rev"
        - "periodic.tolerances.*"
        - "periodic.last_change.*"
        - "trim.iterations"
        - "trim.best_iteration"
        - "trim.periodic_solutions"
        - "trim.jacobian_builds"
        - "trim.periodic_solutions_at_max_revolutions"
        - "trim.revolutions"
        - "periodic.floquet.*"        # revolutions, Arnoldi dimension and wall time of the Floquet analysis

# Per-case overrides, where a case amplifies round-off beyond the default (measured: the same source built with
# FMA contraction, -mfma -ffp-contract=fast, and runs with one input perturbed by one ulp, against the
# reference; README.md). A core that gives bit-identical results passes every case at difference 0 whatever
# the tolerance; the comparator prints "identical" for such files.
cases:
  seed_rotating_beam_ida:
    # IDA's step-size and order choices are discontinuous in the round-off: a round-off change gives another
    # step sequence, and the outputs move by the integrator's own error (README: IDA vs BDF2 2.4e-4 m on this
    # beam). Measured over 3 round-off changes, of the scale: u, rot 4.9e-4; twist 8.6e-3; moments 1.4e-3;
    # forces 2.0e-2 (F, M are not in IDA's error test, case-format.md). Tolerances about 5x those: this case
    # guards against gross changes only.
    rel: 3.0e-3
    files:
      tip.csv: {columns: {twist_deg: {rel: 5.0e-2}}}
      "*.csv": {columns: {"F*_N": {rel: 1.0e-1}, "M*_Nm": {rel: 1.0e-2}}}
  fan_plot_uniform_blade:
    files:
      mode_shapes.csv:
        # the torsion modes 2, 5, 6, 9, 10, 11, whose displacements are round-off (max |u| 7e-9 .. 7e-6 with
        # rot1 770 .. 4100): the normalisation to a largest displacement of 1 divides by round-off, so the whole
        # shape's factor moved by up to 2.8e-5 of rot1 under a round-off change (the shape's ratios did not)
        rows: {"2": {rel: 3.0e-4}, "5": {rel: 3.0e-4}, "6": {rel: 3.0e-4}, "9": {rel: 3.0e-4},
               "10": {rel: 3.0e-4}, "11": {rel: 3.0e-4}}
  # seed_rotor_hover_uniform_1p3deg, seed_rotor_hover_uniform_2deg: no tolerance is possible. In the 0.1
  # release these two marches are unstable from the steady start (a perturbation grows about 2x per time step,
  # at any steps_per_rev, from step ~30; lambda0 jumps from 0.0117 to -0.041, resp. thrust from 136 N to
  # -750 N, within 0.15 revolution): round-off decides the outputs after that. They keep the default and pass
  # only for a bit-identical core (reported to the lead; README.md).
