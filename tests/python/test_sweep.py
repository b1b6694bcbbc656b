"""Sweeps (issue 14): a 20-case collective sweep on a Dask LocalCluster of two workers equals the 20 single
CLI runs bit for bit; a sweep killed halfway resumes and runs only the missing cases; a case that fails
is a row with its reason; the results table in CSV and Parquet."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest
import yaml

from rotorsim import sweep
from rotorsim.output import load_run_yaml

SRC = os.environ.get("ROTORSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("ROTORSIM_EXE", os.path.join(SRC, "build", "rotorsim"))
BASE = os.path.join(SRC, "cases", "seed_rotor_hover_collective.yaml")
CHEAP = "analysis.steps_per_rev=120"  # the sweeps run the case about 60 times
TRIM = os.path.join(SRC, "cases", "seed_rotor_hover_trim.yaml")
COLLECTIVES = [round(2.0 + 0.5 * i, 3) for i in range(20)]  # 2 ... 11.5 deg
KEY = "rotor.control.controls.collective_deg"


def write_sweep(tmp_path, name, body):
    p = tmp_path / f"{name}.yaml"
    p.write_text(yaml.safe_dump(body, sort_keys=False))
    return str(p)


def collective_sweep(tmp_path, name="collective"):
    return write_sweep(tmp_path, name, {"base": BASE, "output": str(tmp_path / name),
                                        "set": {"analysis.steps_per_rev": 120}, "grid": {KEY: COLLECTIVES}})


def csv_files(d):
    return sorted(f for f in os.listdir(d) if f.endswith(".csv"))


def test_collective_sweep_on_two_workers_equals_single_runs(tmp_path):
    path = collective_sweep(tmp_path)
    spec = sweep.read_sweep(path)
    assert len(spec.cases) == 20 and spec.parameters == [KEY]
    df = sweep.run_sweep(spec, workers=2, progress=False)
    assert list(df["status"]) == ["complete"] * 20, df["reason"].tolist()
    assert list(df[KEY]) == COLLECTIVES
    assert len(set(df["pid"])) == 2  # two worker processes shared the cases
    for i, c in enumerate(COLLECTIVES):
        single = tmp_path / "single" / str(i)
        p = subprocess.run([EXE, "run", BASE, "-o", str(single), "--set", CHEAP, "--set", f"{KEY}={c!r}"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        case_dir = tmp_path / "collective" / "cases" / sweep.case_id(i)
        assert csv_files(single) == csv_files(case_dir)
        for f in csv_files(single):
            assert (single / f).read_bytes() == (case_dir / f).read_bytes(), f"case {i} {f}"
        run = load_run_yaml(single / "run.yaml")
        assert df.loc[i, "CT_over_sigma"] == run["periodic"]["CT_over_sigma"]
        assert df.loc[i, "pitch_link_mean_N"] == run["periodic"]["pitch_link_force_N"]["mean"]
        power = pd.read_csv(single / "rotor.csv")["power_W"].mean()
        assert df.loc[i, "mean_power_W"] == power
    # thrust grows with the collective over this range (a sanity check of the row order)
    assert np.all(np.diff(df["CT_over_sigma"].to_numpy()) > 0)
    csv = pd.read_csv(tmp_path / "collective" / "results.csv")
    assert len(csv) == 20 and list(csv["case"]) == [sweep.case_id(i) for i in range(20)]
    pytest.importorskip("pyarrow", reason="pyarrow is installed by scripts/setup.sh into .venv")
    pq = pd.read_parquet(tmp_path / "collective" / "results.parquet")
    pd.testing.assert_frame_equal(pq.reset_index(drop=True), df.reset_index(drop=True), check_dtype=False)


def test_killed_sweep_resumes_with_only_the_missing_cases(tmp_path):
    path = collective_sweep(tmp_path, "killed")
    out = tmp_path / "killed"
    rows = out / "rows"
    env = dict(os.environ)
    cmd = [sys.executable, "-m", "rotorsim", "sweep", path, "--workers", "2"]
    p = subprocess.Popen(cmd, env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    t0 = time.time()
    while time.time() - t0 < 120:
        n = len([f for f in os.listdir(rows) if f.endswith(".json")]) if rows.is_dir() else 0
        if n >= 6:
            break
        time.sleep(0.05)
    os.killpg(p.pid, signal.SIGKILL)  # the sweep and its workers, as a cluster's job killer would
    p.wait()
    time.sleep(0.5)
    before = {f: (rows / f).read_text() for f in os.listdir(rows) if f.endswith(".json")}
    assert 6 <= len(before) < 20, len(before)
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    after = {f: (rows / f).read_text() for f in os.listdir(rows) if f.endswith(".json")}
    assert len(after) == 20
    for f, text in before.items():
        assert after[f] == text, f"{f} was run again"  # same pid, wall time: the row was not redone
    pids_before = {json.loads(t)["pid"] for t in before.values()}
    new = [f for f in after if f not in before]
    assert len(new) == 20 - len(before)
    assert all(json.loads(after[f])["pid"] not in pids_before for f in new)
    df = pd.read_csv(out / "results.csv")
    assert list(df["status"]) == ["complete"] * 20
    # the resumed cases are the same as in an uninterrupted run: compare one with a single run
    i = int(sorted(new)[0][5:9])
    single = tmp_path / "single"
    subprocess.run([EXE, "run", BASE, "-o", str(single), "--set", CHEAP, "--set", f"{KEY}={COLLECTIVES[i]!r}"],
                   check=True,
                   capture_output=True)
    for f in csv_files(single):
        assert (single / f).read_bytes() == (out / "cases" / sweep.case_id(i) / f).read_bytes(), f


def test_failed_cases_are_rows_with_their_reason(tmp_path):
    # trims in hover: two reachable thrusts; an impossible trim (β1c = 1° with the collective alone: in hover
    # the collective moves no cyclic flapping, so no step reduces the error); an override the reader refuses
    path = write_sweep(tmp_path, "trims", {
        "base": TRIM, "output": str(tmp_path / "trims"),
        "set": {"analysis.steps_per_rev": 90},
        "list": [{"trim.targets.CT_over_sigma": 0.05}, {"trim.targets": {"beta_1c_deg": 1.0}},
                 {"trim.targets.CT_over_sigma": 0.07}, {"trim.targets.CT_over_sigma": "lots"}]})
    r = subprocess.run([sys.executable, "-m", "rotorsim", "sweep", path, "--workers", "2"], capture_output=True,
                       text=True)
    assert r.returncode == 3, r.stderr  # not every case complete
    df = pd.read_csv(tmp_path / "trims" / "results.csv")
    df["reason"] = df["reason"].fillna("")
    assert list(df["status"]) == ["complete", "failed", "complete", "failed"]
    assert df.loc[1, "reason"].startswith("trim failed: ") and "beta_1c_deg" in df.loc[1, "reason"]
    assert df.loc[1, "exit_code"] == 3
    assert "trim.targets.CT_over_sigma" in df.loc[3, "reason"] and df.loc[3, "exit_code"] == 2
    assert abs(df.loc[0, "CT_over_sigma"] - 0.05) < 1e-5 and abs(df.loc[2, "CT_over_sigma"] - 0.07) < 1e-5
    assert df.loc[2, "trim_collective_deg"] > df.loc[0, "trim_collective_deg"]
    assert os.path.isfile(tmp_path / "trims" / "cases" / "case-0001" / "run.yaml")


def test_latin_hypercube_is_stratified_and_seeded():
    ranges = {"a": (0.0, 1.0), "b": (-2.0, 2.0)}
    pts = sweep.latin_hypercube(ranges, 16, seed=3)
    assert pts == sweep.latin_hypercube(ranges, 16, seed=3)
    assert pts != sweep.latin_hypercube(ranges, 16, seed=4)
    for k, (lo, hi) in ranges.items():
        strata = sorted(int((p[k] - lo) / (hi - lo) * 16) for p in pts)
        assert strata == list(range(16)), k  # every stratum exactly once


def test_grid_ranges_and_sweep_file_errors(tmp_path):
    path = write_sweep(tmp_path, "g", {"base": BASE, "grid": {KEY: {"start": 4, "stop": 8, "num": 5},
                                                              "rotor.omega_rad_s": [190.0, 200.0]}})
    spec = sweep.read_sweep(path)
    assert len(spec.cases) == 10 and spec.cases[0] == {KEY: 4.0, "rotor.omega_rad_s": 190.0}
    assert spec.output.endswith(os.path.join("out", "sweeps", "g"))
    bad = write_sweep(tmp_path, "bad", {"base": BASE, "grid": {KEY: [1]}, "list": [{KEY: 1}]})
    with pytest.raises(sweep.SweepError, match="bad.yaml: error: grid: give exactly one"):
        sweep.read_sweep(bad)
    bad = write_sweep(tmp_path, "bad2", {"base": BASE, "gird": {KEY: [1]}})
    with pytest.raises(sweep.SweepError, match="bad2.yaml: error: gird: unknown key"):
        sweep.read_sweep(bad)
    bad = write_sweep(tmp_path, "bad3", {"base": "nowhere.yaml", "grid": {KEY: [1]}})
    with pytest.raises(sweep.SweepError, match="bad3.yaml: error: base: no such case file"):
        sweep.read_sweep(bad)
    r = subprocess.run([EXE, "sweep", bad], capture_output=True, text=True)
    assert r.returncode == 2 and "bad3.yaml: error: base" in r.stderr
    # a folder of another sweep is refused, not mixed
    a = write_sweep(tmp_path, "a", {"base": BASE, "output": str(tmp_path / "shared"), "list": [{KEY: 3.0}]})
    b = write_sweep(tmp_path, "b", {"base": BASE, "output": str(tmp_path / "shared"), "list": [{KEY: 4.0}]})
    sweep.run_sweep(sweep.read_sweep(a), serial=True, progress=False)
    with pytest.raises(sweep.SweepError, match="holds a different sweep"):
        sweep.run_sweep(sweep.read_sweep(b), serial=True, progress=False)


def test_sweep_progress_bar_on_a_terminal(tmp_path, capsys):
    path = write_sweep(tmp_path, "bar", {"base": BASE, "set": {"analysis.steps_per_rev": 120},
                                         "output": str(tmp_path / "bar"), "list": [{KEY: 3.0}, {KEY: 4.0}]})
    spec = sweep.read_sweep(path)
    sweep.run_sweep(spec, serial=True, progress=True)
    err = capsys.readouterr().err
    assert "1/2 cases, 0 failed" in err and "2/2 cases, 0 failed" in err and "s left" in err
    sweep.run_sweep(spec, serial=True, progress=False)  # resumed: nothing to run, no bar
    assert "cases," not in capsys.readouterr().err  # (a warning without pyarrow may be there)


def test_sweep_on_a_scheduler_address(tmp_path):
    # --scheduler ADDRESS: the sweep connects to a running Dask scheduler (here a LocalCluster of one worker
    # started by the test, as `dask scheduler` + `dask worker` would be on a cluster) and leaves it running.
    from dask.distributed import Client, LocalCluster

    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None)
    try:
        path = write_sweep(tmp_path, "remote", {"base": BASE, "set": {"analysis.steps_per_rev": 120},
                                                "output": str(tmp_path / "remote"), "list": [{KEY: 3.0}, {KEY: 5.0}]})
        r = subprocess.run([sys.executable, "-m", "rotorsim", "sweep", path, "--scheduler", cluster.scheduler_address],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        df = pd.read_csv(tmp_path / "remote" / "results.csv")
        assert list(df["status"]) == ["complete", "complete"] and len(set(df["pid"])) == 1
        with Client(cluster) as c:
            assert len(c.scheduler_info()["workers"]) == 1  # still up: the sweep closed only its client
    finally:
        cluster.close()
