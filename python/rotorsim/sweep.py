"""Parameter sweeps: a base case and a grid, a list or a Latin hypercube of --set overrides, run in parallel
on Dask (a LocalCluster on this machine's cores by default, or a scheduler's address for a cluster), into
one tidy table of results with one row per case (docs/python.md "Sweeps").

SWEEP.yaml:
    base: cases/seed_rotor_hover_trim.yaml        # relative to the sweep file
    name: collective                              # default: the sweep file's stem
    set: {analysis.periodic.max_revolutions: 40}  # overrides common to every case (optional)
    grid:                                         # the cartesian product of the values ...
      trim.targets.CT_over_sigma: [0.04, 0.06, 0.08]
      rotor.omega_rad_s: {start: 30, stop: 40, num: 3}
    # ... or   list: [{key: value, ...}, ...]
    # ... or   latin_hypercube: {samples: 50, seed: 1, ranges: {key: [low, high], ...}}
    output: out/sweeps/collective                 # default: out/sweeps/<name>, relative to the cwd

The sweep folder holds sweep.yaml (the cases and their overrides, written first, checked on resume),
cases/case-NNNN/ (each case's output folder, a transaction of its own), rows/case-NNNN.json (a case's row,
written atomically when the case ends: what makes a sweep resumable) and results.csv / results.parquet.
A case that fails (a bad override, a solve or a trim that does not converge) is a row with its status and
reason and never stops the sweep; running the sweep again runs only the cases without a row.
"""
from __future__ import annotations

import itertools
import json
import math
import os
import random
import sys
import time
from dataclasses import dataclass, field
from typing import Any, Optional

import yaml

SPEC_KEYS = {"base", "name", "set", "grid", "list", "latin_hypercube", "output"}


class SweepError(ValueError):
    """An invalid sweep file: the message names the file and the key."""


@dataclass
class SweepSpec:
    file: str
    name: str
    base: str
    common: dict
    cases: list  # one dict {key.path: value} per case
    output: str
    kind: str  # grid | list | latin_hypercube
    parameters: list = field(default_factory=list)  # the swept keys, in order


def _err(file: str, key: str, msg: str) -> SweepError:
    return SweepError(f"{file}: error: {key}: {msg}")


def _values(file: str, key: str, v: Any) -> list:
    if isinstance(v, list):
        if not v:
            raise _err(file, key, "an empty list of values")
        return v
    if isinstance(v, dict):
        unknown = set(v) - {"start", "stop", "num"}
        if unknown or not {"start", "stop", "num"} <= set(v):
            raise _err(file, key, "a range is {start: number, stop: number, num: integer >= 1}")
        num = v["num"]
        if not isinstance(num, int) or num < 1 or num > 100000:
            raise _err(file, key + ".num", f"{num!r} (expected an integer in 1 ... 100000)")
        a, b = float(v["start"]), float(v["stop"])
        return [a] if num == 1 else [a + (b - a) * i / (num - 1) for i in range(num)]
    return [v]


def latin_hypercube(ranges: dict, samples: int, seed: int) -> list[dict]:
    """McKay's Latin hypercube: each parameter's range cut into `samples` equal strata, one point drawn in
    each, the strata paired at random across parameters (a seeded generator: the same cases every time)."""
    rng = random.Random(seed)
    cols = {}
    for key, (lo, hi) in ranges.items():
        strata = list(range(samples))
        rng.shuffle(strata)
        cols[key] = [lo + (hi - lo) * (s + rng.random()) / samples for s in strata]
    return [{k: cols[k][i] for k in ranges} for i in range(samples)]


def read_sweep(path: str, output: Optional[str] = None) -> SweepSpec:
    """Read and check a sweep file; `output` overrides its output folder."""
    with open(path, encoding="utf-8") as f:
        try:
            d = yaml.safe_load(f)
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
            raise SweepError(f"{path}{where}: error: not valid YAML: {getattr(e, 'problem', e)}") from None
    if not isinstance(d, dict):
        raise SweepError(f"{path}: error: a sweep file is a mapping (base, grid | list | latin_hypercube)")
    unknown = sorted(set(d) - SPEC_KEYS)
    if unknown:
        raise _err(path, unknown[0], f"unknown key (expected one of {', '.join(sorted(SPEC_KEYS))})")
    if "base" not in d or not isinstance(d["base"], str):
        raise _err(path, "base", "missing (expected the path of the base case file)")
    here = os.path.dirname(os.path.abspath(path))
    base = d["base"] if os.path.isabs(d["base"]) else os.path.join(here, d["base"])
    if not os.path.isfile(base):
        raise _err(path, "base", f"no such case file {base}")
    kinds = [k for k in ("grid", "list", "latin_hypercube") if k in d]
    if len(kinds) != 1:
        raise _err(path, "grid", "give exactly one of grid, list, latin_hypercube")
    kind = kinds[0]
    common = d.get("set") or {}
    if not isinstance(common, dict):
        raise _err(path, "set", "a mapping {key.path: value}")
    spec_v = d[kind]
    if kind == "grid":
        if not isinstance(spec_v, dict) or not spec_v:
            raise _err(path, "grid", "a mapping {key.path: [values] | {start, stop, num}}")
        keys = list(spec_v)
        axes = [_values(path, f"grid.{k}", spec_v[k]) for k in keys]
        cases = [dict(zip(keys, combo)) for combo in itertools.product(*axes)]
    elif kind == "list":
        if not isinstance(spec_v, list) or not spec_v or not all(isinstance(c, dict) for c in spec_v):
            raise _err(path, "list", "a list of mappings {key.path: value}")
        cases = [dict(c) for c in spec_v]
        keys = list(dict.fromkeys(k for c in cases for k in c))
    else:
        if not isinstance(spec_v, dict) or "ranges" not in spec_v or "samples" not in spec_v:
            raise _err(path, "latin_hypercube", "{samples: integer, seed: integer, ranges: {key: [low, high]}}")
        n = spec_v["samples"]
        if not isinstance(n, int) or not 1 <= n <= 100000:
            raise _err(path, "latin_hypercube.samples", f"{n!r} (expected an integer in 1 ... 100000)")
        ranges = spec_v["ranges"]
        if not isinstance(ranges, dict) or not ranges:
            raise _err(path, "latin_hypercube.ranges", "a mapping {key.path: [low, high]}")
        for k, r in ranges.items():
            if not (isinstance(r, list) and len(r) == 2 and all(isinstance(x, (int, float)) for x in r)
                    and math.isfinite(r[0]) and math.isfinite(r[1]) and r[0] < r[1]):
                raise _err(path, f"latin_hypercube.ranges.{k}", f"{r!r} (expected [low, high], low < high)")
        seed = spec_v.get("seed", 0)
        cases = latin_hypercube({k: (float(r[0]), float(r[1])) for k, r in ranges.items()}, n, int(seed))
        keys = list(ranges)
    if len(cases) > 100000:
        raise _err(path, kind, f"{len(cases)} cases (expected at most 100000)")
    name = str(d.get("name") or os.path.splitext(os.path.basename(path))[0])
    out = output or d.get("output") or os.path.join("out", "sweeps", name)
    return SweepSpec(path, name, os.path.abspath(base), dict(common), cases, os.path.abspath(out), kind, keys)


def case_id(i: int) -> str:
    return f"case-{i:04d}"


def _write_atomic(path: str, text: str) -> None:
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _summary_row(outdir: str) -> dict:
    """The summary channels of a case from its output folder: run.yaml's periodic and trim figures, the
    mean rotor thrust and power over the output revolution (rotor.csv), the wall time."""
    row: dict = {}
    from .output import load_run_yaml

    try:
        run = load_run_yaml(os.path.join(outdir, "run.yaml"))
    except OSError:
        return row
    stats = run.get("statistics") or {}
    if "wall_time_s" in stats:
        row["solve_wall_time_s"] = stats["wall_time_s"]
    trim = run.get("trim") or {}
    if trim:
        row["trim_converged"] = trim.get("converged")
        row["trim_iterations"] = trim.get("iterations")
        for k, v in (trim.get("controls") or {}).items():
            row[f"trim_{k}"] = v
    per = run.get("periodic") or {}
    if per:
        row["periodic_converged"] = per.get("converged")
        for k in ("CT_over_sigma", "beta_0_deg", "beta_1c_deg", "beta_1s_deg"):
            if k in per:
                row[k] = per[k]
        link = per.get("pitch_link_force_N") or {}
        if link:
            row["pitch_link_mean_N"] = link.get("mean")
            row["pitch_link_half_peak_to_peak_N"] = link.get("half_peak_to_peak")
        for k, v in (per.get("hub_loads_fixed_frame_N_per_rev") or {}).items():
            row[f"hub_{k}_N_per_rev"] = v
    rotor_csv = os.path.join(outdir, "rotor.csv")
    if os.path.isfile(rotor_csv):
        import pandas as pd

        r = pd.read_csv(rotor_csv)
        if len(r):
            for col in ("thrust_N", "power_W", "CT_over_sigma"):
                if col in r:
                    row[f"mean_{col}"] = float(r[col].mean())
    return row


def run_one(base: str, common: dict, overrides: dict, outdir: str, row_path: str) -> dict:
    """One case of a sweep (runs on a Dask worker): read the base case with the overrides, run it into
    outdir, write its row (atomically) to row_path and return it. Never raises for a bad case: the row
    says failed and why."""
    from . import _api

    t0 = time.perf_counter()
    row: dict = {"status": "failed", "reason": "", "exit_code": 2}
    try:
        case = _api.Case.from_file(base, {**common, **overrides})
        s = _api.run_case(case, outdir, previous="replace", progress=False)
        row.update(status=s["status"], reason=s["reason"], exit_code=s["exit_code"])
        row["warnings"] = "; ".join(s["warnings"])
        row.update(_summary_row(s["results_dir"]))
    except _api.InputError as e:
        row["reason"] = str(e)
    except Exception as e:  # an unusable output folder, a worker without memory ...: the row says so
        row.update(reason=f"{type(e).__name__}: {e}", exit_code=3)
    row["wall_time_s"] = time.perf_counter() - t0
    row["host"] = os.uname().nodename
    row["pid"] = os.getpid()
    _write_atomic(row_path, json.dumps(row, sort_keys=True) + "\n")
    return row


class _Bar:
    """A progress bar with the time left on a terminal (stderr); silent otherwise."""

    def __init__(self, total: int, already: int, enabled: bool):
        self.total, self.done, self.failed = total, already, 0
        self.ran = 0
        self.t0 = time.perf_counter()
        self.enabled = enabled

    def update(self, row: dict) -> None:
        self.done += 1
        self.ran += 1
        self.failed += row.get("status") != "complete"
        if not self.enabled:
            return
        el = time.perf_counter() - self.t0
        left = (self.total - self.done) * el / max(self.ran, 1)
        w = 30
        filled = int(w * self.done / max(self.total, 1))
        sys.stderr.write(f"\r[{'#' * filled}{'.' * (w - filled)}] {self.done}/{self.total} cases"
                         f", {self.failed} failed, {el:.0f} s, {left:.0f} s left  ")
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def _sweep_record(spec: SweepSpec) -> dict:
    return {
        "name": spec.name,
        "base": spec.base,
        "set": spec.common,
        "kind": spec.kind,
        "parameters": spec.parameters,
        "cases": [{"id": case_id(i), "overrides": c} for i, c in enumerate(spec.cases)],
    }


def _client(scheduler: Optional[str], workers: Optional[int]):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    n = workers or os.cpu_count() or 1
    # processes, one thread each: every case owns a core and a process (the solver keeps no shared state).
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def results_table(spec: SweepSpec):
    """The table of the rows written so far (one row per case, in case order; cases without a row are
    `pending`)."""
    import pandas as pd

    rows = []
    for i, ov in enumerate(spec.cases):
        cid = case_id(i)
        row: dict = {"case": cid}
        row.update({k: ov.get(k) for k in spec.parameters})
        p = os.path.join(spec.output, "rows", cid + ".json")
        if os.path.isfile(p):
            with open(p, encoding="utf-8") as f:
                row.update(json.load(f))
        else:
            row.update(status="pending", reason="")
        row["output_dir"] = os.path.join("cases", cid)
        rows.append(row)
    df = pd.DataFrame(rows)
    first = ["case", *spec.parameters, "status", "reason", "exit_code", "wall_time_s"]
    return df[[c for c in first if c in df] + [c for c in df if c not in first]]


def write_results(spec: SweepSpec) -> list[str]:
    """results.csv and results.parquet (Parquet where pyarrow is installed: the set-up's venv has it)."""
    df = results_table(spec)
    paths = [os.path.join(spec.output, "results.csv")]
    df.to_csv(paths[0] + ".tmp", index=False)
    os.replace(paths[0] + ".tmp", paths[0])
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        print(f"{spec.file}: warning: pyarrow is not installed: results.parquet not written", file=sys.stderr)
        return paths
    pq = os.path.join(spec.output, "results.parquet")
    for c in df.columns:  # Parquet columns have one type: mixed values (a list sweep) or collections as text
        kinds = {type(v) for v in df[c] if v is not None}
        if df[c].dtype == object and (len(kinds) > 1 or kinds & {dict, list}):
            df[c] = [None if v is None else str(v) for v in df[c]]
    df.to_parquet(pq + ".tmp", index=False)
    os.replace(pq + ".tmp", pq)
    paths.append(pq)
    return paths


def run_sweep(spec: SweepSpec, scheduler: Optional[str] = None, workers: Optional[int] = None,
              serial: bool = False, progress: Optional[bool] = None):
    """Run the cases of the sweep that have no row yet; returns the results table (a DataFrame).
    serial: in this process, one after the other (no Dask), e.g. as a baseline."""
    os.makedirs(os.path.join(spec.output, "rows"), exist_ok=True)
    os.makedirs(os.path.join(spec.output, "cases"), exist_ok=True)
    record = _sweep_record(spec)
    rec_path = os.path.join(spec.output, "sweep.yaml")
    if os.path.isfile(rec_path):
        with open(rec_path, encoding="utf-8") as f:
            old = yaml.safe_load(f)
        if old != json.loads(json.dumps(record)):
            raise SweepError(f"{spec.file}: error: {spec.output} holds a different sweep (its sweep.yaml "
                             "differs): give another output folder, or remove that one")
    else:
        _write_atomic(rec_path, yaml.safe_dump(record, sort_keys=False))
    todo = [i for i in range(len(spec.cases))
            if not os.path.isfile(os.path.join(spec.output, "rows", case_id(i) + ".json"))]
    bar = _Bar(len(spec.cases), len(spec.cases) - len(todo), sys.stderr.isatty() if progress is None else progress)

    def args(i: int):
        cid = case_id(i)
        return (spec.base, spec.common, spec.cases[i], os.path.join(spec.output, "cases", cid),
                os.path.join(spec.output, "rows", cid + ".json"))

    try:
        if serial or not todo:
            for i in todo:
                bar.update(run_one(*args(i)))
        else:
            from dask.distributed import as_completed

            client, cluster = _client(scheduler, workers)
            try:
                futures = [client.submit(run_one, *args(i), key=f"{spec.name}-{case_id(i)}", pure=False)
                           for i in todo]
                for fut in as_completed(futures):
                    bar.update(fut.result())
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
    finally:
        bar.close()
        write_results(spec)
    return results_table(spec)


def main(argv: list[str]) -> int:
    """rotorsim sweep SWEEP.yaml [-o OUTDIR] [--scheduler ADDRESS] [--workers N] [--serial]"""
    import argparse

    ap = argparse.ArgumentParser(prog="rotorsim sweep", description="Run a parameter sweep (docs/python.md).")
    ap.add_argument("sweep", help="the sweep file (YAML)")
    ap.add_argument("-o", "--output", help="the sweep's folder (default: the file's `output`, else "
                    "out/sweeps/NAME)")
    ap.add_argument("--scheduler", help="address of a Dask scheduler (tcp://HOST:PORT) to run the cases on a "
                    "cluster; default: a LocalCluster on this machine's cores")
    ap.add_argument("--workers", type=int, help="LocalCluster workers (default: the number of cores)")
    ap.add_argument("--serial", action="store_true", help="run in this process, one case after the other")
    a = ap.parse_args(argv)
    try:
        spec = read_sweep(a.sweep, a.output)
    except (SweepError, OSError) as e:
        print(e if isinstance(e, SweepError) else f"{a.sweep}: error: {e}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    try:
        df = run_sweep(spec, a.scheduler, a.workers, a.serial)
    except SweepError as e:
        print(e, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{spec.file}: interrupted: the rows so far are in {spec.output}/results.csv; run the sweep "
              "again to resume", file=sys.stderr)
        return 130
    n_ok = int((df["status"] == "complete").sum())
    print(f"{spec.file}: {len(df)} cases, {n_ok} complete, {len(df) - n_ok} not, in "
          f"{time.perf_counter() - t0:.1f} s: {os.path.join(spec.output, 'results.csv')}", file=sys.stderr)
    return 0 if n_ok == len(df) else 3
