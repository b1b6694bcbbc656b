"""Shared fixtures of tests/python.

Output folders of real cases, made once per session by the rotorsim CLI (ROTORSIM_EXE, default
build/rotorsim); the tests needing them are skipped when that executable does not exist.
"""
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
ROTORSIM_EXE = Path(os.environ.get("ROTORSIM_EXE", REPO / "build" / "rotorsim"))


@pytest.fixture(scope="session")
def rotorsim_exe():
    """The CLI executable; skips the test when it is not built."""
    if not (ROTORSIM_EXE.is_file() and os.access(ROTORSIM_EXE, os.X_OK)):
        pytest.skip(f"no rotorsim executable at {ROTORSIM_EXE} (build it, or set ROTORSIM_EXE)")
    return ROTORSIM_EXE


@pytest.fixture(scope="session")
def case_output(rotorsim_exe, tmp_path_factory):
    """case_output(CASE, *SETS) -> the output folder of cases/CASE.yaml run with --set SETS, run once per session."""
    root = tmp_path_factory.mktemp("case_outputs")
    done = {}

    def run(case, *sets):
        key = (case, sets)
        if key not in done:
            outdir = root / f"{case}-{len(done)}"
            cmd = [str(rotorsim_exe), "run", str(REPO / "cases" / f"{case}.yaml"), "-o", str(outdir)]
            for s in sets:
                cmd += ["--set", s]
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
            if proc.returncode != 0:
                pytest.fail(f"{' '.join(cmd)}: exit {proc.returncode}\n{proc.stderr}")
            done[key] = outdir
        return done[key]

    return run


# The plot tests' cases (tests/python/test_plots.py), cheap settings; times on a 2-core machine.


@pytest.fixture(scope="session")
def forward_flight_trim_output(case_output):
    """Trim in forward flight: trim, pitch_link, harmonics, airloads, stations; 120 steps/rev, every step (2.7 s)."""
    return case_output("seed_rotor_forward_flight_trim", "analysis.steps_per_rev=120", "output.every=1")


@pytest.fixture(scope="session")
def floquet_output(case_output):
    """Periodic with Floquet modes (floquet.csv), pitch links; 120 steps/rev (2.9 s)."""
    return case_output("vacuum_rotor_cyclic_floquet", "analysis.steps_per_rev=120")


@pytest.fixture(scope="session")
def fan_plot_output(case_output):
    """Modes with an Omega sweep: modes.csv, fan_plot.csv (0.2 s)."""
    return case_output("fan_plot_uniform_blade")


@pytest.fixture(scope="session")
def hover_transient_output(case_output):
    """A rotor transient (2 revolutions, output every 10 steps): pitch_link.csv without harmonics.csv (0.2 s)."""
    return case_output("seed_rotor_hover_uniform_1p3deg")


@pytest.fixture(scope="session")
def beam_transient_output(case_output):
    """A non-rotating transient beam (Omega = 0, 0.5 s): motion against time (0.3 s)."""
    return case_output("seed_rotating_beam_default", "rotor.omega_rad_s=0", "analysis.t_end_s=0.5")


@pytest.fixture(scope="session")
def static_output(case_output):
    """A static beam: one time only (0.1 s)."""
    return case_output("static_tip_load_elastica")
