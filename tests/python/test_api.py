"""The Python package's API against the CLI (issue 14): results in memory equal the CLI's CSV files to the
last bit, the reader's errors arrive as exceptions with the same message, solves release the GIL."""
import os
import subprocess
import threading
import time

import numpy as np
import pandas as pd
import pytest
import yaml

import rotorsim
from rotorsim.output import load_run_yaml
from rotorsim import _rotorsim

SRC = os.environ.get("ROTORSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXE = os.environ.get("ROTORSIM_EXE", os.path.join(SRC, "build", "rotorsim"))


def case_path(name):
    return os.path.join(SRC, "cases", name + ".yaml")


def cli_run(case, outdir, sets=()):
    args = [EXE, "run", case, "-o", str(outdir)]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    return outdir


def read_csv(path):
    return pd.read_csv(path, float_precision="round_trip")


# Three cases, one per kind of result: a static solve (geometrically nonlinear), a hover trim (periodic
# response, pitch link, airloads, harmonics, trim history) and a modal analysis with its fan plot.
CASES = {
    "static_tip_load_elastica": [],
    "seed_rotor_hover_trim": [],
    "fan_plot_uniform_blade": [],
}


@pytest.fixture(scope="module", params=list(CASES))
def cli_and_python(request, tmp_path_factory):
    name = request.param
    out = cli_run(case_path(name), tmp_path_factory.mktemp(name) / "out", CASES[name])
    res = rotorsim.run(case_path(name), CASES[name])
    return name, out, res


def test_python_tables_equal_cli_csv_to_the_last_bit(cli_and_python):
    name, out, res = cli_and_python
    assert res.ok, res.reason
    assert res.status == "complete"
    csvs = sorted(f[:-4] for f in os.listdir(out) if f.endswith(".csv"))
    compared = 0
    for table in res.tables:
        path = os.path.join(out, table + ".csv")
        if not os.path.exists(path):
            assert res.frame(table).empty, f"{table} has rows but the CLI wrote no file"
            continue
        cli = read_csv(path)
        py = res.csv_values(table)
        assert list(py.columns) == list(cli.columns), table
        assert len(py) == len(cli), table
        for c in cli.columns:
            a = py[c].to_numpy()
            b = cli[c].to_numpy(dtype=a.dtype)  # a float column whose values are all whole reads as int
            # bit for bit: the in-memory value printed with the writer's digits reads back to the CSV's double
            if a.dtype == np.float64:
                a, b = a.view(np.uint64), b.view(np.uint64)
            assert np.array_equal(a, b), f"{table}.{c}"
        compared += 1
    assert compared >= 1 and compared >= len([t for t in res.tables if t in csvs])
    # the frame itself (unrounded) agrees with the CSV to the writer's 12 digits
    t = res.tables[0]
    cli = read_csv(os.path.join(out, t + ".csv"))
    np.testing.assert_allclose(res[t].to_numpy(float), cli.to_numpy(float), rtol=1e-11, atol=0)


def test_summaries_equal_run_yaml(cli_and_python):
    name, out, res = cli_and_python
    run = load_run_yaml(os.path.join(out, "run.yaml"))
    assert run["status"] == res.status
    if res.trim is not None:
        for k, v in res.trim["controls"].items():
            assert float("%.12g" % v) + 0.0 == run["trim"]["controls"][k], k
        assert res.trim["converged"] == run["trim"]["converged"]
        h = read_csv(os.path.join(out, "harmonics.csv"))
        ph = res.harmonics
        assert list(ph["quantity"]) == list(h["quantity"])
        for c in ("cos", "sin"):
            assert np.array_equal([float("%.12g" % v) + 0.0 for v in ph[c]], h[c].to_numpy()), c
    if name == "fan_plot_uniform_blade":
        m = read_csv(os.path.join(out, "modes.csv"))
        pm = res.modes[~res.modes["fan_plot"]]
        assert len(pm) == len(m)
        assert np.array_equal([float("%.12g" % v) for v in pm["frequency_hz"]], m["frequency_hz"].to_numpy())
        fan = read_csv(os.path.join(out, "fan_plot.csv"))
        assert int(res.modes["fan_plot"].sum()) == len(fan)


def check_stderr(args):
    p = subprocess.run([EXE, "check", *args], capture_output=True, text=True)
    assert p.returncode == 2
    return p.stderr.strip()


def test_input_errors_carry_the_readers_message(tmp_path):
    case = case_path("seed_rotor_hover_trim")
    with pytest.raises(rotorsim.InputError) as e:
        rotorsim.Case.from_file(case, {"rotor.blades": 0})
    assert str(e.value) == check_stderr([case, "--set", "rotor.blades=0"])
    assert e.value.key == "rotor.blades" and e.value.file == "--set"
    assert isinstance(e.value, ValueError)

    bad = tmp_path / "bad.yaml"
    text = open(case).read().replace("blades: ", "blades: -", 1)
    bad.write_text(text)
    with pytest.raises(rotorsim.InputError) as e:
        rotorsim.Case.from_file(bad)
    msg = check_stderr([str(bad)])
    assert str(e.value) == msg
    assert e.value.line > 1 and e.value.column >= 1
    assert f":{e.value.line}:{e.value.column}: error: " in msg

    with pytest.raises(rotorsim.InputError) as e:
        rotorsim.Case.from_file(tmp_path / "missing.yaml")
    assert str(e.value) == check_stderr([str(tmp_path / "missing.yaml")])

    d = yaml.safe_load(open(case))
    d["rotor"]["omega_rad_s"] = "fast"
    with pytest.raises(rotorsim.InputError) as e:
        rotorsim.Case.from_dict(d, file=str(tmp_path / "from_dict.yaml"))
    assert "rotor.omega_rad_s" in str(e.value) and str(e.value).startswith(str(tmp_path / "from_dict.yaml") + ":")


def test_a_case_from_a_dict_equals_the_file():
    path = case_path("static_tip_load_elastica")
    d = yaml.safe_load(open(path))
    a = rotorsim.Case.from_dict(d, file=path).analysis().run()
    b = rotorsim.Case.from_file(path).analysis().run()
    assert a.ok and b.ok
    for t in b.tables:
        assert np.array_equal(a.array(t), b.array(t)), t


def test_overrides_in_code_equal_the_cli_set(tmp_path):
    # a Python value (here a list, written as YAML flow text) overrides as the CLI's --set text does
    path = case_path("static_tip_load_elastica")
    case = rotorsim.Case.from_file(path)
    c2 = case.with_overrides({"loads[0].force_N": [0.0, 0.0, 8.0], "analysis.newton.tol": 1e-11})
    assert c2.overrides == ["loads[0].force_N=[0.0, 0.0, 8.0]", "analysis.newton.tol=1e-11"]
    out = cli_run(path, tmp_path / "cli", ["loads[0].force_N=[0, 0, 8]", "analysis.newton.tol=1e-11"])
    res = c2.analysis().run()
    tip = read_csv(os.path.join(out, "tip.csv"))
    assert np.array_equal(res.csv_values("tip").to_numpy(), tip.to_numpy())
    base = read_csv(cli_run(path, tmp_path / "base") / "tip.csv")
    assert not np.array_equal(base.to_numpy(), tip.to_numpy())  # the override did change the answer


def test_run_case_writes_the_same_folder_as_the_cli(tmp_path):
    path = case_path("static_tip_load_elastica")
    cli = cli_run(path, tmp_path / "cli")
    s = rotorsim.run_case(path, tmp_path / "py")
    assert s["ok"] and s["status"] == "complete" and s["exit_code"] == 0
    for f in sorted(os.listdir(cli)):
        if f.endswith(".csv"):
            assert open(cli / f, "rb").read() == open(tmp_path / "py" / f, "rb").read(), f
    with pytest.raises(rotorsim.OutputFolderError):
        rotorsim.run_case(path, tmp_path / "py", previous="refuse")
    with pytest.raises(ValueError):
        rotorsim.run_case(path, tmp_path / "py", previous="sometimes")


def test_progress_callback_and_stop():
    case = rotorsim.Case.from_file(case_path("seed_rotor_hover_trim"))
    seen = []
    res = case.analysis().trim(progress=lambda p: seen.append(p) or True)
    assert res.ok
    kinds = {p["kind"] for p in seen}
    assert {"revolution", "trim_iteration"} <= kinds
    revs = [p for p in seen if p["kind"] == "revolution"]
    assert [p["revolution"] for p in revs] == sorted(p["revolution"] for p in revs)
    assert res.trim["revolutions"] >= revs[-1]["revolution"] - 1

    stopped = case.analysis().periodic(progress=lambda p: p["revolution"] < 2)
    assert not stopped.ok and stopped.status == "failed" and "observer" in stopped.reason

    def boom(p):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        case.analysis().periodic(progress=boom)


def test_solves_release_the_gil():
    case = rotorsim.Case.from_file(case_path("seed_rotor_hover_trim"))
    ticks = []
    done = threading.Event()

    def solve():
        case.analysis().trim()
        done.set()

    t = threading.Thread(target=solve)
    t0 = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.002)
    t.join()
    wall = time.perf_counter() - t0
    # With the GIL held for the whole solve this thread would tick once or twice; released, it ticks
    # about every 2 ms (a loaded machine slows it, hence a quarter of that rate).
    assert wall > 0.5
    assert len(ticks) > 0.25 * wall / 0.002


def test_type_stubs_name_what_the_module_has():
    stub = os.path.join(os.path.dirname(_rotorsim.__file__), "_rotorsim.pyi")
    assert os.path.exists(stub)
    import ast

    tree = ast.parse(open(stub).read())
    names = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    assert names >= {"Case", "Analysis", "Result", "run_case", "InputError", "OutputFolderError"}
    for n in tree.body:
        if isinstance(n, ast.ClassDef):
            obj = getattr(_rotorsim, n.name)
            for m in n.body:
                if isinstance(m, ast.FunctionDef) and not m.name.startswith("__"):
                    assert hasattr(obj, m.name), f"{n.name}.{m.name}"
    for name in names:
        assert hasattr(_rotorsim, name), name
    assert _rotorsim.Analysis.trim.__doc__ is not None


def run_on_pty(args):
    """Run with stderr on a pseudo-terminal; return (exit code, what the terminal showed)."""
    import pty

    try:
        master, slave = pty.openpty()
    except OSError as e:  # a container or chroot without /dev/pts
        pytest.skip(f"no pseudo-terminal here ({e})")
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=slave, stdin=subprocess.DEVNULL)
    os.close(slave)
    chunks = []
    while True:
        try:
            b = os.read(master, 65536)
        except OSError:  # EIO: the child closed the terminal
            break
        if not b:
            break
        chunks.append(b)
    os.close(master)
    return p.wait(), b"".join(chunks).decode(errors="replace")


def test_progress_on_a_terminal_and_quiet_otherwise(tmp_path):
    case = case_path("seed_rotor_hover_trim")
    rc, shown = run_on_pty([EXE, "run", case, "-o", str(tmp_path / "tty")])
    assert rc == 0
    lines = [ln for ln in shown.replace("\r", "\n").splitlines() if ln.strip()]
    revs = [ln for ln in lines if ": revolution " in ln]
    trims = [ln for ln in lines if ": trim iteration " in ln]
    assert revs and trims
    assert "state change" in revs[-1] and "(tol 1.0e-04)" in revs[-1]
    assert "CT_over_sigma" in trims[-1] and "max |error|/tol" in trims[-1]
    # the last trim line's error is the trim's own final error (trim.csv)
    trim = read_csv(tmp_path / "tty" / "trim.csv")
    last = trim.iloc[-1]
    assert f"max |error|/tol {last['residual_norm']:.3g}" in trims[-1]
    p = subprocess.run([EXE, "run", case, "-o", str(tmp_path / "pipe")], capture_output=True, text=True)
    assert p.returncode == 0 and "revolution" not in p.stderr and "\r" not in p.stderr

    import io

    from rotorsim.progress import TerminalProgress

    buf = io.StringIO()
    shown_py = TerminalProgress("hover", buf, enabled=True)
    res = rotorsim.Case.from_file(case).analysis().trim(progress=shown_py)
    assert res.ok
    text = buf.getvalue()
    assert "hover: revolution 1 (periodic solution 1): state change" in text
    assert text.count("trim iteration") == res.trim["iterations"] + 1  # the start point is iteration 0
    quiet = io.StringIO()
    rotorsim.Case.from_file(case_path("static_tip_load_elastica")).analysis().run(
        progress=TerminalProgress("x", quiet))
    assert quiet.getvalue() == ""


def test_ctrl_c_stops_a_solve_and_raises_keyboard_interrupt(tmp_path):
    # A child Python marches the seed beam for a long time; SIGINT during the solve (the GIL released)
    # must stop it at the end of a step and raise KeyboardInterrupt in Python, promptly.
    import signal
    import sys

    script = tmp_path / "march.py"
    script.write_text(
        "import sys, rotorsim\n"
        f"case = rotorsim.Case.from_file({case_path('seed_rotating_beam')!r}, {{'analysis.t_end_s': 1000.0}})\n"
        "a = case.analysis()\n"
        "print('marching', flush=True)\n"
        "try:\n"
        "    a.march()\n"
        "except KeyboardInterrupt:\n"
        "    print('KeyboardInterrupt', flush=True)\n"
        "    sys.exit(7)\n")
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "marching"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 7 and "KeyboardInterrupt" in out


def test_analyses_in_threads_equal_serial_runs():
    # The GIL released, analyses run truly concurrently (Dask's threaded workers do this): the library keeps
    # no shared mutable state, so each equals its serial run bit for bit (BDF2 with airloads, IDA, modes).
    cases = [rotorsim.Case.from_file(case_path(n)) for n in
             ("seed_rotor_hover_trim", "fan_plot_uniform_blade", "seed_rotating_beam_ida")]
    serial = [c.analysis().run() for c in cases]
    results = [None] * 6
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, cases[i % 3].analysis().run()))
               for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i, r in enumerate(results):
        ref = serial[i % 3]
        assert r.ok and r.tables == ref.tables
        for t in ref.tables:
            assert np.array_equal(r.array(t), ref.array(t)), (i, t)
        if ref.modes.size:
            pd.testing.assert_frame_equal(r.modes, ref.modes, check_exact=True)
