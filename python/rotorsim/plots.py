"""The standard plots of a rotorsim output folder (issue 14; docs/plots.md).

Each plot function takes an output folder (a path, or an Output from rotorsim.output.read_output) and returns
a matplotlib Figure; it raises NoDataError (a ValueError) when the folder lacks the file or columns it needs.

    from rotorsim import plots
    plots.pitch_link_load("out/seed_rotor_hover_trim").savefig("pitch_link.png")
    plots.plot_all("out/seed_rotor_hover_trim", fmt="svg")        # every plot the folder has data for

The command line is `rotorsim plot OUTDIR [--format png|svg] [--dest DIR]` (main below).

Figures are made with matplotlib.figure.Figure, not pyplot: no GUI backend and no global figure state is
involved, so this module works headless and does not change the caller's matplotlib backend.

"Final revolution": the rows with time_s in (t_last - 2 pi/Omega, t_last], Omega = input.rotor.omega_rad_s of
run.yaml; for periodic and trim analyses the per-step files hold exactly that revolution. Blade m's own
azimuth is psi_m = psi_deg + 360 (m - 1)/N (mod 360), psi_deg being the rotor azimuth (blade 1's).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import matplotlib
import numpy as np
import pandas as pd
import yaml
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from .output import NotAnOutputFolder, Output, read_output

__all__ = [
    "NoDataError", "pitch_link_load", "blade_motion", "disk_airloads", "disk_grid", "deformed_shape",
    "campbell", "mode_damping", "trim_convergence", "work_precision", "plot_all", "main", "PLOTS",
]

FORMATS = ("png", "svg")
DPI = 100


class NoDataError(ValueError):
    """The output folder has no data for the requested plot."""


# ---------------------------------------------------------------------------------------------- helpers


def _table(out: Output, name: str, columns: Sequence[str], plot: str) -> pd.DataFrame:
    df = out.get(name)
    if df is None or df.empty:
        raise NoDataError(f"{out.path}: {plot} needs {name}.csv, which this folder does not have (or is empty)")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise NoDataError(f"{out.path}/{name}.csv: {plot} needs the column(s) {', '.join(missing)}")
    return df


def _title(out: Output, what: str) -> str:
    title = f"{what}: {out.case_name} ({out.analysis} analysis)"
    if out.status and out.status != "complete":
        title += f" [run {out.status}]"
    return title


def _figure(out: Output, what: str, nrows: int = 1, ncols: int = 1, size: Tuple[float, float] = (8.0, 5.0),
            sharex: bool = False, **subplot_kw) -> Tuple[Figure, np.ndarray]:
    fig = Figure(figsize=size, layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False, sharex=sharex, subplot_kw=subplot_kw or None)
    fig.suptitle(_title(out, what))
    return fig, axes


def _final_revolution(df: pd.DataFrame, out: Output) -> pd.DataFrame:
    """The rows of the last revolution (every row when the rotor does not spin)."""
    omega = out.omega_rad_s
    if omega <= 0.0 or df.empty:
        return df
    period = 2.0 * math.pi / omega
    t = df["time_s"].to_numpy()
    return df[t > t.max() - period * (1.0 - 1e-9)]


def _blade_azimuth_deg(df: pd.DataFrame, out: Output) -> np.ndarray:
    """psi_m = psi_deg + 360 (m - 1)/N, wrapped to [0, 360)."""
    blade = df["blade"].to_numpy()
    return np.mod(df["psi_deg"].to_numpy() + 360.0 * (blade - 1) / out.blades, 360.0)


def _by_azimuth(df: pd.DataFrame, out: Output) -> Tuple[np.ndarray, pd.DataFrame]:
    """One blade's rows sorted by its own azimuth psi_m; returns (psi_m sorted, rows in that order)."""
    psi = _blade_azimuth_deg(df, out)
    order = np.argsort(psi, kind="stable")
    return psi[order], df.iloc[order]


def _harmonic_count(out: Output) -> int:
    n = int(((out.input.get("output") or {}).get("harmonics", -1)))
    return n if n > 0 else max(10, 2 * out.blades)


def _fourier_amplitudes(y: np.ndarray, n_max: int) -> Tuple[np.ndarray, np.ndarray]:
    """Amplitudes of harmonics 1..n of evenly spaced samples of one revolution (rfft); n < M/2 for M samples."""
    m = len(y)
    n = np.arange(1, min(n_max, (m - 1) // 2) + 1)
    spectrum = np.fft.rfft(y) / m
    return n, 2.0 * np.abs(spectrum[n])


def _evenly_spaced(psi_sorted: np.ndarray) -> bool:
    if len(psi_sorted) < 3:
        return False
    step = 360.0 / len(psi_sorted)
    gaps = np.diff(np.append(psi_sorted, psi_sorted[0] + 360.0))
    return bool(np.allclose(gaps, step, rtol=0.0, atol=1e-6 * step))


# ----------------------------------------------------------------------------------------- the plots


def pitch_link_load(out) -> Figure:
    """Pitch-link force over the final revolution, and its harmonics.

    Left: pitch_link.csv `force_N` (tension positive) of each blade against the blade's own azimuth psi_m.
    Right: the amplitude of harmonics n >= 1 of each blade's force (grouped bars; the mean n = 0 is in the
    legend). The amplitudes are the rows `quantity == "pitch_link.force_N"` of harmonics.csv (periodic and
    trim analyses, analysed at every time step) when it has them; otherwise (a transient) they are computed
    by an FFT (numpy.fft.rfft) of the final revolution's output rows of pitch_link.csv, which must be evenly
    spaced in azimuth (else the panel says so and stays empty).
    """
    out = read_output(out)
    pl = _final_revolution(_table(out, "pitch_link", ("time_s", "psi_deg", "blade", "force_N"),
                                  "pitch_link_load"), out)
    fig, axes = _figure(out, "pitch-link load", 1, 2, size=(11.0, 4.6))
    ax, axh = axes[0]
    for blade, rows in pl.groupby("blade", sort=True):
        psi, rows = _by_azimuth(rows, out)
        ax.plot(psi, rows["force_N"].to_numpy(), label=f"blade {blade}")
    ax.set_xlabel("blade azimuth ψ (deg)")
    ax.set_ylabel("pitch-link force (N, tension +)")
    ax.set_xlim(0.0, 360.0)
    ax.set_xticks(np.arange(0, 361, 90))
    ax.set_title("final revolution")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)

    bars: Dict[int, Tuple[np.ndarray, np.ndarray, float]] = {}
    h = out.get("harmonics")
    rows_h = None if h is None or "quantity" not in h else h[h["quantity"] == "pitch_link.force_N"]
    if rows_h is not None and not rows_h.empty:
        source = "harmonics.csv"
        for blade, g in rows_h.groupby("blade", sort=True):
            g = g.sort_values("n")
            mean = g.loc[g["n"] == 0, "cos"]
            g = g[g["n"] >= 1]
            bars[int(blade)] = (g["n"].to_numpy(), g["amplitude"].to_numpy(),
                                float(mean.iloc[0]) if len(mean) else float("nan"))
    else:
        source = "FFT of the final revolution"
        for blade, rows in pl.groupby("blade", sort=True):
            psi, rows = _by_azimuth(rows, out)
            if _evenly_spaced(psi):
                y = rows["force_N"].to_numpy()
                n, amp = _fourier_amplitudes(y, _harmonic_count(out))
                bars[int(blade)] = (n, amp, float(np.mean(y)))
        if not bars:
            axh.text(0.5, 0.5, "no harmonics: the final revolution's\nsamples are not evenly spaced",
                     ha="center", va="center", transform=axh.transAxes)
    width = 0.8 / max(1, len(bars))
    for i, (blade, (n, amp, mean)) in enumerate(bars.items()):
        axh.bar(n + (i - (len(bars) - 1) / 2.0) * width, amp, width=width,
                label=f"blade {blade} (mean {mean:.4g} N)")
    axh.set_xlabel("harmonic n (per rev)")
    axh.set_ylabel("amplitude (N)")
    axh.set_title(f"harmonics ({source})")
    n_top = max((int(n.max()) for n, _, _ in bars.values() if len(n)), default=0)
    if n_top:
        axh.set_xticks(np.arange(1, n_top + 1))
        axh.legend(fontsize=8)
    axh.grid(True, axis="y", alpha=0.3)
    return fig


def blade_motion(out, blade: int = 1) -> Figure:
    """Flap, lag and torsion of one blade at the output stations.

    Panels: `flap_m` (u3, up +), `lag_m` (-u2, aft +) from tip.csv (the tip) and stations.csv (each
    `r_over_R`), and `twist_deg` (elastic twist) from tip.csv (stations.csv has no torsion). On a spinning
    rotor against the blade's own azimuth psi_m over the final revolution; without rotation against
    `time_s` over the whole record. A folder with a single time (static) has no motion to plot.
    """
    out = read_output(out)
    tip = _table(out, "tip", ("time_s", "psi_deg", "blade", "flap_m", "lag_m", "twist_deg"), "blade_motion")
    st = out.get("stations")
    spinning = out.omega_rad_s > 0.0
    if tip["time_s"].nunique() < 2:
        raise NoDataError(f"{out.path}/tip.csv: one time only: no motion to plot (see deformed_shape)")
    fig, axes = _figure(out, f"blade {blade} motion", 3, 1, size=(8.0, 8.5), sharex=True)
    series: List[Tuple[str, pd.DataFrame]] = [("tip", tip[tip["blade"] == blade])]
    if st is not None and not st.empty and {"r_over_R", "flap_m", "lag_m"} <= set(st.columns):
        for r, rows in st[st["blade"] == blade].groupby("r_over_R", sort=True):
            series.append((f"r/R = {r:g}", rows))
    if series[0][1].empty:
        raise NoDataError(f"{out.path}/tip.csv: no rows of blade {blade}")
    for label, rows in series:
        if spinning:
            x, rows = _by_azimuth(_final_revolution(rows, out), out)
        else:
            x = rows["time_s"].to_numpy()
        axes[0, 0].plot(x, rows["flap_m"].to_numpy(), label=label)
        axes[1, 0].plot(x, rows["lag_m"].to_numpy(), label=label)
        if label == "tip":
            axes[2, 0].plot(x, rows["twist_deg"].to_numpy(), label=label)
    axes[0, 0].set_ylabel("flap u3 (m, up +)")
    axes[1, 0].set_ylabel("lag −u2 (m, aft +)")
    axes[2, 0].set_ylabel("tip twist_deg (deg, nose up +)")
    if spinning:
        axes[2, 0].set_xlabel("blade azimuth ψ (deg), final revolution")
        axes[2, 0].set_xlim(0.0, 360.0)
        axes[2, 0].set_xticks(np.arange(0, 361, 90))
    else:
        axes[2, 0].set_xlabel("time (s)")
    for ax in axes[:, 0]:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def disk_grid(out, column: str = "lift_N_m", blade: int = 1) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """airloads.csv COLUMN of one blade over the final revolution as a grid: (psi_deg[k], r_m[j], Z[k, j]).

    psi is the blade's own azimuth psi_m, sorted, and the first azimuth is repeated at +360 deg so that the
    grid closes the disk; r_m are the Gauss points.
    """
    out = read_output(out)
    air = _table(out, "airloads", ("time_s", "psi_deg", "blade", "r_m", column), "disk_airloads")
    rows = _final_revolution(air[air["blade"] == blade], out)
    if rows.empty:
        raise NoDataError(f"{out.path}/airloads.csv: no rows of blade {blade}")
    grid = pd.DataFrame({"psi": _blade_azimuth_deg(rows, out), "r": rows["r_m"].to_numpy(),
                         "z": rows[column].to_numpy()}).pivot_table(index="psi", columns="r", values="z")
    psi = grid.index.to_numpy()
    z = grid.to_numpy()
    if len(psi) < 2 or grid.shape[1] < 2:
        raise NoDataError(f"{out.path}/airloads.csv: too few azimuths or stations for a disk plot")
    return np.append(psi, psi[0] + 360.0), grid.columns.to_numpy(), np.vstack([z, z[:1]])


def disk_airloads(out, blade: int = 1) -> Figure:
    """Sectional lift (and pitching moment) over the rotor disk, as filled polar contours over (r, psi).

    From airloads.csv `lift_N_m` and `moment_Nm_m` (about the aerodynamic centre, nose up) of one blade at
    its own azimuth over the final revolution (disk_grid). The disk is seen from above: psi = 0 downstream
    (bottom), psi = 90 deg to the right for a counter-clockwise rotor (CONVENTIONS.md; mirrored for
    `rotation: cw`), the radius r from the hub centre. The moment panel is left out when that column is
    constant (e.g. c_m0 = 0 and no offset). Each polar Axes keeps its ContourSet as `ax.contour_set`.
    """
    out = read_output(out)
    fields = [("lift_N_m", "sectional lift (N/m)")]
    air = _table(out, "airloads", ("time_s", "psi_deg", "blade", "r_m", "lift_N_m"), "disk_airloads")
    if "moment_Nm_m" in air and air["moment_Nm_m"].nunique() > 1:
        fields.append(("moment_Nm_m", "sectional pitching moment (N·m/m)"))
    fig, axes = _figure(out, f"airloads over the disk (blade {blade}, final revolution)", 1, len(fields),
                        size=(5.6 * len(fields), 5.4), projection="polar")
    rotor = out.input.get("rotor") or {}
    radius = float(rotor.get("radius_m", 0.0)) or None
    for ax, (column, label) in zip(axes[0], fields):
        psi, r, z = disk_grid(out, column, blade)
        cs = ax.contourf(np.radians(psi), r, z.T, levels=16, cmap="viridis")
        ax.contour_set = cs
        ax.set_theta_zero_location("S")
        ax.set_theta_direction(-1 if rotor.get("rotation") == "cw" else 1)
        ax.set_ylim(0.0, radius or float(r.max()))
        ax.set_rlabel_position(157.5)
        ax.tick_params(axis="y", labelsize=7)
        ax.set_xlabel("azimuth ψ (deg), ψ = 0 downstream; radius r (m)")
        ax.set_title(column)
        fig.colorbar(cs, ax=ax, shrink=0.75, pad=0.08, label=label)
    return fig


def deformed_shape(out, blade: int = 1, count: int = 6) -> Figure:
    """The blade's deformed shape: span.csv `u1_m, u2_m, u3_m` (frame a) against `r_m` at a few times.

    Up to COUNT times evenly spread over the final revolution (over the record without rotation), one line
    per time, labelled with the blade's azimuth psi_m (or the time when the rotor does not spin).
    """
    out = read_output(out)
    span = _table(out, "span", ("time_s", "psi_deg", "blade", "r_m", "u1_m", "u2_m", "u3_m"), "deformed_shape")
    rows = _final_revolution(span[span["blade"] == blade], out)
    if rows.empty:
        raise NoDataError(f"{out.path}/span.csv: no rows of blade {blade}")
    times = np.unique(rows["time_s"].to_numpy())
    pick = times[np.unique(np.linspace(0, len(times) - 1, min(count, len(times))).round().astype(int))]
    fig, axes = _figure(out, f"blade {blade} deformed shape", 3, 1, size=(8.0, 8.5), sharex=True)
    spinning = out.omega_rad_s > 0.0
    for t in pick:
        snap = rows[rows["time_s"] == t].sort_values("r_m", kind="stable")
        if spinning:
            label = f"ψ = {_blade_azimuth_deg(snap.iloc[:1], out)[0]:.4g}°"
        else:
            label = f"t = {t:.4g} s"
        for ax, col in zip(axes[:, 0], ("u1_m", "u2_m", "u3_m")):
            ax.plot(snap["r_m"].to_numpy(), snap[col].to_numpy(), marker=".", label=label)
    axes[0, 0].set_ylabel("u1, radial (m)")
    axes[1, 0].set_ylabel("u2, toward the leading edge (m)")
    axes[2, 0].set_ylabel("u3, flapwise up (m)")
    axes[2, 0].set_xlabel("station r_m (m)")
    for ax in axes[:, 0]:
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=8, ncol=2)
    return fig


def campbell(out, max_per_rev: Optional[int] = None) -> Figure:
    """Campbell diagram from fan_plot.csv: `frequency_hz` against `omega_rad_s`, one line per `mode`.

    The dashed lines are n/rev, f = n Omega / 2 pi, for n = 1 ... max_per_rev (default: enough to pass the
    highest frequency, at most 12); the dotted vertical line is the case's operating Omega
    (input.rotor.omega_rad_s). Lines are labelled "mode K (KIND)", KIND the most frequent `kind` over the
    sweep, "n/rev" and "operating Ω".
    """
    out = read_output(out)
    fan = _table(out, "fan_plot", ("omega_rad_s", "mode", "frequency_hz"), "campbell")
    fig, axes = _figure(out, "Campbell diagram", size=(8.0, 6.0))
    ax = axes[0, 0]
    groups = list(fan.groupby("mode", sort=True))
    colours = matplotlib.colormaps["tab10" if len(groups) <= 10 else "tab20"].colors
    for i, (mode, rows) in enumerate(groups):
        rows = rows.sort_values("omega_rad_s", kind="stable")
        kind = f" ({rows['kind'].mode().iloc[0]})" if "kind" in rows else ""
        ax.plot(rows["omega_rad_s"].to_numpy(), rows["frequency_hz"].to_numpy(), marker="o", ms=4,
                color=colours[i % len(colours)], label=f"mode {mode}{kind}")
    om_max = float(fan["omega_rad_s"].max())
    f_max = float(fan["frequency_hz"].max())
    if om_max > 0.0:
        per_rev_hz = om_max / (2.0 * math.pi)
        n_max = max_per_rev or int(min(12, max(1, math.ceil(f_max / per_rev_hz))))
        om = np.array([0.0, om_max])
        for n in range(1, n_max + 1):
            ax.plot(om, n * om / (2.0 * math.pi), ls="--", lw=0.8, color="grey", label=f"{n}/rev")
            if n * per_rev_hz <= 1.05 * f_max:
                ax.annotate(f"{n}/rev", (om_max, n * per_rev_hz), fontsize=7, color="grey",
                            xytext=(2, 0), textcoords="offset points", va="center")
    if out.omega_rad_s > 0.0:
        ax.axvline(out.omega_rad_s, ls=":", color="k", lw=1.0, label="operating Ω")
    ax.set_xlim(0.0, om_max * 1.06 if om_max > 0 else None)
    ax.set_ylim(0.0, 1.05 * f_max)
    ax.set_xlabel("spin rate Ω (rad/s)")
    ax.set_ylabel("frequency (Hz)")
    ax.grid(True, alpha=0.3)
    mode_lines = [l for l in ax.get_lines() if l.get_label().startswith("mode ")]
    ax.legend(handles=mode_lines, fontsize=7, loc="upper left", ncol=2)
    return fig


def mode_damping(out) -> Figure:
    """Damping ratio per mode: `damping_ratio` of modes.csv and/or floquet.csv, one bar per `mode`.

    The tick labels give the mode number, `kind`, the frequency (`frequency_hz`) and, for Floquet modes, the
    multiblade group `mbc`. One panel per file present.
    """
    out = read_output(out)
    panels = [(name, out[name]) for name in ("modes", "floquet")
              if name in out and not out[name].empty and {"mode", "damping_ratio"} <= set(out[name].columns)]
    if not panels:
        raise NoDataError(f"{out.path}: mode_damping needs modes.csv or floquet.csv with damping_ratio")
    fig, axes = _figure(out, "modal damping", len(panels), 1, size=(max(8.0, 0.7 * max(len(p[1]) for p in panels)),
                                                                   4.2 * len(panels)))
    for ax, (name, df) in zip(axes[:, 0], panels):
        mode = df["mode"].to_numpy()
        ax.bar(mode, df["damping_ratio"].to_numpy(), color="tab:blue" if name == "modes" else "tab:purple")
        labels = []
        for _, row in df.iterrows():
            parts = [str(row["mode"])]
            if "kind" in df:
                parts.append(str(row["kind"]))
            if "frequency_hz" in df:
                parts.append(f"{row['frequency_hz']:.3g} Hz")
            if "mbc" in df:
                parts.append(str(row["mbc"]).replace("cyclic_", "cyc. "))
            labels.append("\n".join(parts))
        ax.set_xticks(mode)
        ax.set_xticklabels(labels, fontsize=7)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("mode (number, kind, frequency)")
        ax.set_ylabel("damping ratio ζ (-)")
        ax.set_title(f"{name}.csv" + (" (Floquet, final periodic state)" if name == "floquet" else ""))
        ax.grid(True, axis="y", alpha=0.3)
    return fig


def trim_convergence(out) -> Figure:
    """Trim history from trim.csv against `iteration`.

    Top (log scale): each target's error |ACHIEVED - target_ACHIEVED| / tol, tol from run.yaml
    trim.targets.NAME.tol, and `residual_norm` (their maximum; <= 1 is converged, the dashed line).
    Below: the controls (`collective_deg, cyclic_cos_deg, cyclic_sin_deg`, or `tilt_cos_deg, tilt_sin_deg`
    and `height_m` in its own panel).
    """
    out = read_output(out)
    trim = _table(out, "trim", ("iteration", "residual_norm"), "trim_convergence")
    it = trim["iteration"].to_numpy()
    angles = [c for c in ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg", "tilt_cos_deg", "tilt_sin_deg")
              if c in trim]
    heights = [c for c in ("height_m",) if c in trim]
    nrows = 2 + bool(heights)
    fig, axes = _figure(out, "trim convergence", nrows, 1, size=(8.0, 3.2 * nrows + 1.0), sharex=True)
    ax = axes[0, 0]
    targets = ((out.run.get("trim") or {}).get("targets")) or {}
    for col in [c for c in trim.columns if c.startswith("target_")]:
        name = col[len("target_"):]
        tol = (targets.get(name) or {}).get("tol")
        if name in trim and tol:
            err = np.abs(trim[name].to_numpy() - trim[col].to_numpy()) / float(tol)
            ax.semilogy(it, err, marker="o", label=f"{name}: |error| / {float(tol):g}")
    ax.semilogy(it, trim["residual_norm"].to_numpy(), marker="s", color="k", lw=1.5, label="residual_norm (max)")
    ax.axhline(1.0, color="grey", ls="--", lw=0.8)
    ax.set_ylabel("|achieved − target| / tol (-)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    for col in angles:
        axes[1, 0].plot(it, trim[col].to_numpy(), marker="o", label=col)
    axes[1, 0].set_ylabel("control angle (deg)")
    axes[1, 0].legend(fontsize=8)
    for col in heights:
        axes[2, 0].plot(it, trim[col].to_numpy(), marker="o", label=col)
        axes[2, 0].set_ylabel("swashplate height (m)")
        axes[2, 0].legend(fontsize=8)
    for a in axes[:, 0]:
        a.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("trim iteration (-)")
    axes[-1, 0].set_xticks(it)
    return fig


def work_precision(csv_path) -> Figure:
    """The seed beam's work-precision chart from bench/bench_work_precision.cpp's CSV.

    One panel per `omega_rad_s`: `wall_ms` against max(`err_u1_mm`, `err_u2_mm`, `err_u3_mm`) of each row with
    ok == yes, log-log, one marker per discretization (`elements` x `order`) and one colour per `integrator`;
    dt_s = 1e-3 large, other steps small and faint. BeamDyn's figures quoted in issue 11 (3.7 mm, 3.8 x the
    time of the seed's 10 x order 1 BDF2 at dt 1e-3) are starred; dashed: the 1 mm target, dotted: 40 ms.
    """
    df = pd.read_csv(csv_path, dtype={"ok": str, "integrator": str})
    df = df[df["ok"] == "yes"].copy()
    if df.empty:
        raise NoDataError(f"{csv_path}: no rows with ok == yes")
    df["err_mm"] = df[["err_u1_mm", "err_u2_mm", "err_u3_mm"]].max(axis=1)
    colours = {"bdf2": "tab:red", "generalized_alpha": "tab:orange", "esdirk3": "tab:blue", "esdirk4": "tab:green"}
    markers = "os^vD<>phx*+XdP8H"
    meshes = sorted({(int(e), int(p)) for e, p in zip(df["elements"], df["order"])}, key=lambda m: (m[1], m[0]))
    omegas = sorted(df["omega_rad_s"].unique())
    fig = Figure(figsize=(6.5 * len(omegas), 5.2))
    axes = fig.subplots(1, len(omegas), squeeze=False)[0]

    def pick(sub, integrator, elements, order):
        rows = sub[(sub["integrator"] == integrator) & (sub["elements"] == elements) & (sub["order"] == order)
                   & (sub["dt_s"] == 1e-3)]
        return None if rows.empty else rows.iloc[0]

    for ax, om in zip(axes, omegas):
        sub = df[df["omega_rad_s"] == om]
        for _, r in sub.iterrows():
            fine = r["dt_s"] == 1e-3
            ax.loglog(r["wall_ms"], r["err_mm"], markers[meshes.index((int(r["elements"]), int(r["order"])))
                                                         % len(markers)],
                      color=colours.get(r["integrator"], "k"), alpha=1.0 if fine else 0.35,
                      markersize=7 if fine else 4)
        seed = pick(sub, "bdf2", 10, 1)
        if seed is not None:
            ax.loglog(3.8 * seed["wall_ms"], 3.7, "k*", markersize=14)
            ax.annotate("BeamDyn (issue 11)", (3.8 * seed["wall_ms"], 3.7), textcoords="offset points",
                        xytext=(6, 6))
        default = pick(sub, "esdirk3", 2, 3)
        if default is not None:
            ax.annotate("default: 2 x order 3, esdirk3", (default["wall_ms"], default["err_mm"]),
                        textcoords="offset points", xytext=(-40, -22), arrowprops=dict(arrowstyle="->", lw=0.8))
        if seed is not None:
            ax.annotate("seed: 10 x order 1, bdf2", (seed["wall_ms"], seed["err_u3_mm"]),
                        textcoords="offset points", xytext=(-30, 14), arrowprops=dict(arrowstyle="->", lw=0.8))
        ax.axhline(1.0, color="grey", lw=0.8, ls="--")
        ax.axvline(40.0, color="grey", lw=0.8, ls=":")
        ax.set_xlabel("wall time of the analysis (ms)")
        ax.set_ylabel("max tip displacement error over 0-1 s (mm)")
        ax.set_title(f"seed beam, Omega = {om:g} rad/s")
        ax.grid(True, which="both", alpha=0.3)
    handles = [Line2D([], [], color=c, marker="o", ls="", label=k) for k, c in colours.items()]
    handles += [Line2D([], [], color="k", marker=markers[i % len(markers)], ls="", label=f"{n} x order {p}")
                for i, (n, p) in enumerate(meshes)]
    fig.legend(handles=handles, loc="center right", fontsize=8)
    fig.text(0.01, 0.01, "large markers: dt = 1e-3 s (the seed's); small: 2e-3 and 5e-4. Dashed: 1 mm target; "
             "dotted: 40 ms target.", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 0.86, 1))
    return fig


# ----------------------------------------------------------------------------------- all plots, CLI

#: The output-folder plots plot_all makes, by file name.
PLOTS: Dict[str, Callable[[Output], Figure]] = {
    "pitch_link_load": pitch_link_load,
    "blade_motion": blade_motion,
    "disk_airloads": disk_airloads,
    "deformed_shape": deformed_shape,
    "campbell": campbell,
    "mode_damping": mode_damping,
    "trim_convergence": trim_convergence,
}


def plot_all(outdir, fmt: str = "png", dest=None) -> List[Path]:
    """Save every plot OUTDIR has data for as DEST/NAME.FMT (DEST default OUTDIR/plots); returns the paths.

    NAME is a key of PLOTS; FMT is png (at 100 dpi) or svg, else ValueError. Plots without data are skipped.
    """
    if fmt not in FORMATS:
        raise ValueError(f"format {fmt!r}: expected one of {', '.join(FORMATS)}")
    out = read_output(outdir)
    dest = Path(dest) if dest is not None else out.path / "plots"
    written = []
    for name, plot in PLOTS.items():
        try:
            fig = plot(out)
        except NoDataError:
            continue
        dest.mkdir(parents=True, exist_ok=True)
        path = dest / f"{name}.{fmt}"
        fig.savefig(path, format=fmt, dpi=DPI)
        written.append(path)
    return written


def main(argv: Optional[Sequence[str]] = None) -> int:
    """`rotorsim plot OUTDIR [--format png|svg] [--dest DIR]`: plot_all, printing the paths written.

    Exit 0 on success (also when the folder has data for no plot, which is said on stderr), 2 when OUTDIR is
    not an output folder (no run.yaml), cannot be read, or the arguments are bad.
    """
    parser = argparse.ArgumentParser(
        prog="rotorsim plot",
        description="Draw the standard plots of a rotorsim output folder (docs/plots.md).")
    parser.add_argument("outdir", metavar="OUTDIR", help="output folder of a run (holds run.yaml)")
    parser.add_argument("--format", choices=FORMATS, default="png", help="image format (default png)")
    parser.add_argument("--dest", metavar="DIR", help="folder for the images (default OUTDIR/plots)")
    try:
        args = parser.parse_args(list(sys.argv[1:] if argv is None else argv))
    except SystemExit as e:  # --help (0) or bad arguments (2): return the code instead of exiting
        return int(e.code or 0)
    try:
        written = plot_all(args.outdir, fmt=args.format, dest=args.dest)
    except NotAnOutputFolder as e:
        print(f"rotorsim plot: error: {e}", file=sys.stderr)
        return 2
    except (OSError, ValueError, yaml.YAMLError) as e:
        print(f"rotorsim plot: error: {args.outdir}: {e}".replace("\n", " "), file=sys.stderr)
        return 2
    for path in written:
        print(path)
    if not written:
        print(f"rotorsim plot: {args.outdir}: no data for any plot", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
