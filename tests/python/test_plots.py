"""rotorsim.output and rotorsim.plots on real output folders (fixtures in conftest.py).

Each plot is checked by its content: the plotted data equal the CSV columns they come from (exactly, where
the plot only selects and orders rows), axis labels carry units, the title names the case and the analysis.
"""
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from rotorsim import plots
from rotorsim.output import NotAnOutputFolder, read_output

REPO = Path(__file__).resolve().parents[2]
UNIT = re.compile(r"\(.+\)")  # a label's unit in parentheses: "(N)", "(deg)", "(-)"


# ------------------------------------------------------------------------------------------- helpers


def title_of(fig):
    return " ".join(t.get_text() for t in fig.texts)


def check_title(fig, out):
    title = title_of(fig)
    assert out.case_name in title and out.analysis in title, title


def check_units(ax, x=True, y=True):
    if x:
        assert UNIT.search(ax.get_xlabel()), f"x label without a unit: {ax.get_xlabel()!r}"
    if y:
        assert UNIT.search(ax.get_ylabel()), f"y label without a unit: {ax.get_ylabel()!r}"


def lines_by_label(ax):
    return {line.get_label(): line for line in ax.get_lines()}


def final_revolution(df, out):
    """Rows with time_s in (t_last - T, t_last], computed here independently of plots._final_revolution."""
    period = 2 * math.pi / out.run["input"]["rotor"]["omega_rad_s"]
    return df[df["time_s"] > df["time_s"].max() - period * (1 - 1e-9)]


def by_blade_azimuth(rows, blades):
    """One blade's rows and their own azimuth psi_m = psi + 360 (m - 1)/N mod 360, sorted by it."""
    psi = np.mod(rows["psi_deg"].to_numpy() + 360.0 * (rows["blade"].to_numpy() - 1) / blades, 360.0)
    order = np.argsort(psi, kind="stable")
    return psi[order], rows.iloc[order]


def as_floats(node):
    """safe_load's result with the strings like 1e-05 made floats."""
    if isinstance(node, dict):
        return {k: as_floats(v) for k, v in node.items()}
    if isinstance(node, list):
        return [as_floats(v) for v in node]
    if isinstance(node, str) and re.fullmatch(r"[-+]?[0-9]+(\.[0-9]*)?[eE][-+]?[0-9]+", node):
        return float(node)
    return node


def bar_heights(container):
    return np.array([p.get_height() for p in container])


# ------------------------------------------------------------------------------------------- output.py


def test_read_output_reads_run_yaml_and_every_csv(forward_flight_trim_output):
    out = read_output(forward_flight_trim_output)
    csvs = sorted(p.stem for p in Path(forward_flight_trim_output).glob("*.csv"))
    assert sorted(out.tables) == csvs
    assert {"tip", "pitch_link", "airloads", "trim", "harmonics", "stations", "span"} <= set(out.tables)
    for name in csvs:
        expected = pd.read_csv(Path(forward_flight_trim_output) / f"{name}.csv", comment="#",  # airfoil_used
                               float_precision="round_trip")
        pd.testing.assert_frame_equal(out[name], expected, check_exact=True)
    with open(Path(forward_flight_trim_output) / "run.yaml") as f:
        plain = yaml.safe_load(f)
    # The summaries write e.g. tol 1e-05 without a decimal point, a string to YAML 1.1's safe_load;
    # read_output reads those as floats and is otherwise safe_load.
    assert plain["trim"]["targets"]["CT_over_sigma"]["tol"] == "1e-05"
    assert out.run["trim"]["targets"]["CT_over_sigma"]["tol"] == 1e-05
    assert out.run == as_floats(plain)
    assert out.case_name == "seed_rotor_forward_flight_trim"
    assert out.analysis == "trim" and out.status == "complete"
    assert "trim" in out and "modes" not in out
    with pytest.raises(KeyError, match="no modes.csv"):
        out["modes"]
    assert read_output(out) is out


def test_read_output_refuses_a_folder_without_run_yaml(tmp_path):
    (tmp_path / "tip.csv").write_text("time_s,u1_m\n0,1\n")
    with pytest.raises(NotAnOutputFolder, match="no run.yaml"):
        read_output(tmp_path)


# ------------------------------------------------------------------------------------------- the plots


def test_pitch_link_load_lines_and_harmonics_csv_bars(forward_flight_trim_output):
    out = read_output(forward_flight_trim_output)
    fig = plots.pitch_link_load(out)
    check_title(fig, out)
    ax, axh = fig.axes[:2]
    check_units(ax)
    check_units(axh)
    link = out["pitch_link"]  # a trim: the file holds the final revolution only
    lines = lines_by_label(ax)
    assert sorted(lines) == [f"blade {b}" for b in range(1, 5)]
    for b in range(1, 5):
        psi, rows = by_blade_azimuth(link[link["blade"] == b], 4)
        assert len(psi) == 120
        assert np.array_equal(lines[f"blade {b}"].get_xdata(), psi)
        assert np.array_equal(lines[f"blade {b}"].get_ydata(), rows["force_N"].to_numpy())
    assert "harmonics.csv" in axh.get_title()
    h = out["harmonics"]
    assert len(axh.containers) == 4
    for b, container in zip(range(1, 5), axh.containers):
        rows = h[(h["quantity"] == "pitch_link.force_N") & (h["blade"] == b) & (h["n"] >= 1)].sort_values("n")
        assert len(rows) == 10
        assert np.array_equal(bar_heights(container), rows["amplitude"].to_numpy())
        assert container.get_label().startswith(f"blade {b} ")


def test_pitch_link_fft_equals_harmonics_csv(forward_flight_trim_output):
    """Without harmonics.csv the bars are an FFT of pitch_link.csv; output.every = 1 samples every step, as
    harmonics.csv does, so both must agree to rounding (1e-9 of the force's range: different sums)."""
    out = read_output(forward_flight_trim_output)
    h = out.tables.pop("harmonics")
    fig = plots.pitch_link_load(out)
    axh = fig.axes[1]
    assert "FFT" in axh.get_title()
    scale = np.ptp(out["pitch_link"]["force_N"])
    for b, container in zip(range(1, 5), axh.containers):
        rows = h[(h["quantity"] == "pitch_link.force_N") & (h["blade"] == b) & (h["n"] >= 1)].sort_values("n")
        assert np.allclose(bar_heights(container), rows["amplitude"].to_numpy(), rtol=0, atol=1e-9 * scale)


def test_pitch_link_fft_of_a_transient_final_revolution(hover_transient_output):
    out = read_output(hover_transient_output)
    fig = plots.pitch_link_load(out)
    check_title(fig, out)
    ax, axh = fig.axes[:2]
    assert "FFT" in axh.get_title()
    link = final_revolution(out["pitch_link"], out)
    assert out["pitch_link"]["time_s"].nunique() > link["time_s"].nunique() == 36  # 2 revolutions, every 10 deg
    for b, container in zip(range(1, 5), axh.containers):
        psi, rows = by_blade_azimuth(link[link["blade"] == b], 4)
        y = rows["force_N"].to_numpy()
        assert np.array_equal(lines_by_label(ax)[f"blade {b}"].get_ydata(), y)
        # the amplitude by the Fourier sums over the samples' own azimuths (rounding: 1e-12 of the mean)
        n = np.arange(1, 11)[:, None]
        c = 2 / len(y) * np.sum(y * np.cos(n * np.radians(psi)), axis=1)
        s = 2 / len(y) * np.sum(y * np.sin(n * np.radians(psi)), axis=1)
        assert np.allclose(bar_heights(container), np.hypot(c, s), rtol=0, atol=1e-12 * abs(y.mean()))


def test_blade_motion_tip_and_station(forward_flight_trim_output):
    out = read_output(forward_flight_trim_output)
    fig = plots.blade_motion(out)
    check_title(fig, out)
    flap, lag, twist = fig.axes[:3]
    for ax in (flap, lag, twist):
        check_units(ax, x=ax is twist)
    assert "ψ" in twist.get_xlabel()
    psi_tip, tip = by_blade_azimuth(out["tip"][out["tip"]["blade"] == 1], 4)
    st = out["stations"]
    psi_st, st = by_blade_azimuth(st[(st["blade"] == 1)], 4)
    assert set(lines_by_label(flap)) == {"tip", "r/R = 0.7"}
    for ax, col in ((flap, "flap_m"), (lag, "lag_m")):
        lines = lines_by_label(ax)
        assert np.array_equal(lines["tip"].get_xdata(), psi_tip)
        assert np.array_equal(lines["tip"].get_ydata(), tip[col].to_numpy())
        assert np.array_equal(lines["r/R = 0.7"].get_xdata(), psi_st)
        assert np.array_equal(lines["r/R = 0.7"].get_ydata(), st[col].to_numpy())
    assert np.array_equal(lines_by_label(twist)["tip"].get_ydata(), tip["twist_deg"].to_numpy())


def test_blade_motion_against_time_without_rotation(beam_transient_output, static_output):
    out = read_output(beam_transient_output)
    fig = plots.blade_motion(out)
    check_title(fig, out)
    flap = fig.axes[0]
    assert "time (s)" in fig.axes[2].get_xlabel()
    tip = out["tip"]
    assert tip["time_s"].iloc[-1] == pytest.approx(0.5)
    assert np.array_equal(lines_by_label(flap)["tip"].get_xdata(), tip["time_s"].to_numpy())
    assert np.array_equal(lines_by_label(flap)["tip"].get_ydata(), tip["flap_m"].to_numpy())
    with pytest.raises(plots.NoDataError, match="one time only"):
        plots.blade_motion(static_output)


def test_disk_airloads_grid_and_contours(forward_flight_trim_output):
    out = read_output(forward_flight_trim_output)
    air = out["airloads"][out["airloads"]["blade"] == 1]
    psi, r, z = plots.disk_grid(out, "lift_N_m")
    assert len(psi) == 121 and psi[-1] == psi[0] + 360.0 and np.array_equal(z[-1], z[0])
    assert np.array_equal(r, np.unique(air["r_m"]))
    expected = air.assign(psi_m=np.mod(air["psi_deg"], 360.0)).set_index(["psi_m", "r_m"])["lift_N_m"]
    for k in (0, 37, 119):
        for j in (0, len(r) - 1):
            assert z[k, j] == expected.loc[(psi[k], r[j])]
    fig = plots.disk_airloads(out)
    check_title(fig, out)
    polar = [ax for ax in fig.axes if ax.name == "polar"]
    assert [ax.get_title() for ax in polar] == ["lift_N_m", "moment_Nm_m"]  # c_m from pitch-rate terms
    for ax, col in zip(polar, ("lift_N_m", "moment_Nm_m")):
        cs = ax.contour_set
        assert cs.zmin == air[col].min() and cs.zmax == air[col].max()
        assert cs.levels[0] <= cs.zmin and cs.levels[-1] >= cs.zmax
        assert np.mod(ax.get_theta_offset(), 2 * math.pi) == pytest.approx(1.5 * math.pi)  # psi = 0 at the bottom
        assert ax.get_theta_direction() == 1                          # counter-clockwise seen from above
        assert "(deg)" in ax.get_xlabel() and "(m)" in ax.get_xlabel()
    colorbar_labels = [ax.get_ylabel() for ax in fig.axes if ax.name != "polar"]
    assert "sectional lift (N/m)" in colorbar_labels
    assert "sectional pitching moment (N·m/m)" in colorbar_labels


def test_deformed_shape_snapshots(forward_flight_trim_output, static_output):
    out = read_output(forward_flight_trim_output)
    fig = plots.deformed_shape(out, count=4)
    check_title(fig, out)
    span = out["span"][out["span"]["blade"] == 1]
    times = np.unique(span["time_s"])
    for ax, col in zip(fig.axes[:3], ("u1_m", "u2_m", "u3_m")):
        check_units(ax, x=ax is fig.axes[2])
        lines = ax.get_lines()
        assert len(lines) == 4
        for line, t in zip(lines, times[[0, 40, 79, 119]]):
            snap = span[span["time_s"] == t].sort_values("r_m")
            assert np.array_equal(line.get_xdata(), snap["r_m"].to_numpy())
            assert np.array_equal(line.get_ydata(), snap[col].to_numpy())
    static = read_output(static_output)
    fig = plots.deformed_shape(static)
    line = fig.axes[2].get_lines()
    assert len(line) == 1 and line[0].get_label() == "t = 0 s"
    assert np.array_equal(line[0].get_ydata(), static["span"].sort_values("r_m")["u3_m"].to_numpy())


def test_campbell_modes_and_per_rev_lines(fan_plot_output):
    out = read_output(fan_plot_output)
    fig = plots.campbell(out)
    check_title(fig, out)
    ax = fig.axes[0]
    check_units(ax)
    fan = out["fan_plot"]
    lines = lines_by_label(ax)
    for mode, rows in fan.groupby("mode"):
        line = lines[f"mode {mode} ({rows['kind'].mode().iloc[0]})"]
        assert np.array_equal(line.get_xdata(), rows["omega_rad_s"].to_numpy())
        assert np.array_equal(line.get_ydata(), rows["frequency_hz"].to_numpy())
    per_rev = sorted((int(k.split("/")[0]), v) for k, v in lines.items() if k.endswith("/rev"))
    assert [n for n, _ in per_rev] == list(range(1, len(per_rev) + 1))
    om_max = fan["omega_rad_s"].max()
    assert per_rev[-1][0] * om_max / (2 * math.pi) >= fan["frequency_hz"].max() or per_rev[-1][0] == 12
    for n, line in per_rev:
        assert np.allclose(line.get_ydata(), n * np.array(line.get_xdata()) / (2 * math.pi), rtol=1e-15)
    assert list(lines["operating Ω"].get_xdata()) == [4.0, 4.0]


def test_mode_damping_bars(fan_plot_output, floquet_output):
    for folder, name in ((fan_plot_output, "modes"), (floquet_output, "floquet")):
        out = read_output(folder)
        fig = plots.mode_damping(out)
        check_title(fig, out)
        ax = fig.axes[0]
        check_units(ax)
        assert name in ax.get_title()
        df = out[name]
        assert np.array_equal(bar_heights(ax.containers[0]), df["damping_ratio"].to_numpy())
        ticks = [t.get_text() for t in ax.get_xticklabels()]
        assert [t.split("\n")[:2] for t in ticks] == [[str(m), k] for m, k in zip(df["mode"], df["kind"])]
    assert (df["damping_ratio"] > 0).all() and len(df) == 8  # floquet: 8 modes, all damped


def test_trim_convergence(forward_flight_trim_output):
    out = read_output(forward_flight_trim_output)
    fig = plots.trim_convergence(out)
    check_title(fig, out)
    err_ax, ctl_ax = fig.axes[:2]
    check_units(err_ax, x=False)
    check_units(ctl_ax)
    assert err_ax.get_yscale() == "log"
    trim = out["trim"]
    it = trim["iteration"].to_numpy()
    lines = lines_by_label(err_ax)
    assert np.array_equal(lines["residual_norm (max)"].get_ydata(), trim["residual_norm"].to_numpy())
    targets = out.run["trim"]["targets"]
    assert set(targets) == {"CT_over_sigma", "beta_1c_deg", "beta_1s_deg"}
    worst = np.zeros(len(trim))
    for name, spec in targets.items():
        (line,) = [v for k, v in lines.items() if k.startswith(f"{name}:")]
        err = np.abs(trim[name] - trim[f"target_{name}"]).to_numpy() / spec["tol"]
        assert np.array_equal(line.get_xdata(), it) and np.array_equal(line.get_ydata(), err)
        worst = np.maximum(worst, err)
    assert np.allclose(worst, trim["residual_norm"], rtol=1e-9)  # the file's norm is this maximum
    for col in ("collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"):
        assert np.array_equal(lines_by_label(ctl_ax)[col].get_ydata(), trim[col].to_numpy())


def test_missing_data_raises_no_data_error(fan_plot_output, forward_flight_trim_output):
    for plot in (plots.pitch_link_load, plots.disk_airloads, plots.trim_convergence):
        with pytest.raises(plots.NoDataError):
            plot(fan_plot_output)
    for plot in (plots.campbell, plots.mode_damping):
        with pytest.raises(plots.NoDataError):
            plot(forward_flight_trim_output)
    assert issubclass(plots.NoDataError, ValueError)


def test_work_precision_points_are_the_csv_rows():
    src = REPO / "docs" / "work_precision.csv"
    fig = plots.work_precision(src)
    df = pd.read_csv(src)
    df = df[df["ok"] == "yes"]
    axes = [ax for ax in fig.axes if ax.get_title().startswith("seed beam")]
    assert len(axes) == df["omega_rad_s"].nunique()
    for ax, (om, rows) in zip(axes, df.groupby("omega_rad_s")):
        check_units(ax)
        assert ax.get_xscale() == ax.get_yscale() == "log"
        assert f"{om:g} rad/s" in ax.get_title()
        points = sorted((float(line.get_xdata()[0]), float(line.get_ydata()[0])) for line in ax.get_lines()
                        if len(line.get_xdata()) == 1 and line.get_markersize() != 14)  # not BeamDyn's star
        err = rows[["err_u1_mm", "err_u2_mm", "err_u3_mm"]].max(axis=1)
        assert points == sorted(zip(rows["wall_ms"], err))


# ------------------------------------------------------------------------------------------- plot_all, main

PNG = b"\x89PNG\r\n\x1a\n"


def test_plot_all_writes_valid_png_and_svg(forward_flight_trim_output, fan_plot_output, tmp_path):
    written = plots.plot_all(forward_flight_trim_output, fmt="png", dest=tmp_path / "png")
    assert [p.name for p in written] == ["pitch_link_load.png", "blade_motion.png", "disk_airloads.png",
                                         "deformed_shape.png", "trim_convergence.png"]
    for p in written:
        assert p.parent == tmp_path / "png" and p.read_bytes().startswith(PNG)
    written = plots.plot_all(fan_plot_output, fmt="svg", dest=tmp_path / "svg")
    assert [p.name for p in written] == ["deformed_shape.svg", "campbell.svg", "mode_damping.svg"]
    for p in written:
        head = p.read_bytes()[:400]
        assert head.startswith(b"<?xml") and b"<svg" in head
    with pytest.raises(ValueError, match="format 'pdf'"):
        plots.plot_all(fan_plot_output, fmt="pdf", dest=tmp_path / "pdf")
    assert not (tmp_path / "pdf").exists()


def test_plot_all_default_dest_is_outdir_plots(fan_plot_output, tmp_path):
    folder = tmp_path / "copy"
    shutil.copytree(fan_plot_output, folder)
    written = plots.plot_all(folder)
    assert written and all(p.parent == folder / "plots" and p.suffix == ".png" for p in written)


def test_main_exit_codes(fan_plot_output, tmp_path, capsys):
    assert plots.main([str(fan_plot_output), "--format", "svg", "--dest", str(tmp_path / "d")]) == 0
    printed = capsys.readouterr().out.split()
    assert printed == [str(tmp_path / "d" / f"{n}.svg") for n in ("deformed_shape", "campbell", "mode_damping")]
    assert all(Path(p).is_file() for p in printed)
    for bad in ([str(tmp_path / "absent")], [str(tmp_path)]):  # no folder; a folder without run.yaml
        assert plots.main(bad) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "no run.yaml" in err and err.startswith("rotorsim plot: error:")
    assert plots.main([str(fan_plot_output), "--format", "gif"]) == 2
    assert "invalid choice" in capsys.readouterr().err
    assert plots.main(["--help"]) == 0
    assert "rotorsim plot" in capsys.readouterr().out
