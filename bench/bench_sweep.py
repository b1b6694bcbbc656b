"""Throughput of a sweep (issue 14): the same N cases of cases/sweeps/hover_collective.yaml's base run
(1) one after the other through the CLI, as a shell loop would (the baseline), (2) `rotorsim sweep --serial`
(one process, no Dask), (3) `rotorsim sweep` on a Dask LocalCluster with W workers. Prints cases per second
and the ratio to the baseline, all measured in this run.

    PYTHONPATH=build/python .venv/bin/python bench/bench_sweep.py [N [W]]       (or the `bench_sweep` target)
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

import yaml

from rotorsim import sweep


def main():
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    exe = os.environ.get("ROTORSIM_EXE", os.path.join(repo, "build", "rotorsim"))
    base = os.path.join(repo, "cases", "seed_rotor_hover_collective.yaml")
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    workers = int(sys.argv[2]) if len(sys.argv) > 2 else (os.cpu_count() or 2)
    key = "rotor.control.controls.collective_deg"
    values = [round(10.0 * i / max(n - 1, 1), 6) for i in range(n)]
    scratch = tempfile.mkdtemp(prefix="bench_sweep-")


    def sweep_file(name):
        p = os.path.join(scratch, name + ".yaml")
        with open(p, "w") as f:
            yaml.safe_dump({"base": base, "output": os.path.join(scratch, name), "list": [{key: v} for v in values]}, f)
        return p


    try:
        t0 = time.perf_counter()
        for i, v in enumerate(values):
            subprocess.run([exe, "run", base, "-o", os.path.join(scratch, "loop", str(i)), "--set", f"{key}={v!r}"],
                           check=True, capture_output=True)
        t_loop = time.perf_counter() - t0

        t0 = time.perf_counter()
        df = sweep.run_sweep(sweep.read_sweep(sweep_file("serial")), serial=True, progress=False)
        t_serial = time.perf_counter() - t0
        assert (df["status"] == "complete").all()

        t0 = time.perf_counter()
        df = sweep.run_sweep(sweep.read_sweep(sweep_file("dask")), workers=workers, progress=False)
        t_dask = time.perf_counter() - t0
        assert (df["status"] == "complete").all()
        case_s = df["wall_time_s"].mean()

        print(f"{n} cases of {os.path.basename(base)} (mean {case_s:.3f} s per case on a worker), {os.cpu_count()} cores")
        print(f"{'how':38s} {'wall s':>8s} {'cases/s':>8s} {'ratio':>6s}")
        for name, t in [("CLI one after the other (baseline)", t_loop), ("rotorsim sweep --serial", t_serial),
                        (f"rotorsim sweep, LocalCluster x{workers}", t_dask)]:
            print(f"{name:38s} {t:8.2f} {n / t:8.2f} {t_loop / t:6.2f}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


# Dask's worker processes are spawned: they import this file as a module, which must not run the
# tutorial again.
if __name__ == "__main__":
    main()
