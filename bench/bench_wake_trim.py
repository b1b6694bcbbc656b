#!/usr/bin/env python3
"""Cost of the seed's hover trims with a vortex wake (issue 15: the free-wake seed hover trim within 60 s):
cases/seed_rotor_hover_trim_free_wake.yaml and cases/seed_rotor_hover_trim_prescribed_wake.yaml run one after
the other in the same run, wall times from run.yaml; the free-wake trim is reported against the limit and as a
ratio to the prescribed-wake trim (release 0.1 has no free wake, so no earlier build can run the case).
Usage: ROTORSIM_EXE=build/rotorsim python3 bench/bench_wake_trim.py [repeats]"""
import os
import re
import subprocess
import sys
import tempfile

exe = os.environ.get("ROTORSIM_EXE", "build/rotorsim")
src = os.environ.get("ROTORSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), ".."))
repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 1
cases = ["seed_rotor_hover_trim_free_wake", "seed_rotor_hover_trim_prescribed_wake"]
times, revs = {}, {}
with tempfile.TemporaryDirectory() as tmp:
    for name in cases:
        case = os.path.join(src, "cases", name + ".yaml")
        best = None
        for _ in range(repeats):
            out = os.path.join(tmp, "out-" + name)
            subprocess.run([exe, "run", case, "-o", out, "--previous", "replace"], check=True, capture_output=True)
            run = open(os.path.join(out, "run.yaml")).read()
            wall = float(re.search(r"^wall_time_s: (\S+)", run, re.M).group(1))
            best = wall if best is None else min(best, wall)
            trim = open(os.path.join(out, "trim.csv")).read().strip().splitlines()
            revs[name] = trim[-1].split(",")[1]
        times[name] = best
print(f"seed hover trims to C_T/sigma = 0.066, best of {repeats}:")
for name in cases:
    print(f"  {name:40s} {times[name]:8.2f} s  ({revs[name]} revolutions)")
fw, pw = times[cases[0]], times[cases[1]]
print(f"  free wake / prescribed wake: {fw / pw:.2f}x; free-wake trim {fw:.1f} s against the 60 s limit "
      f"({'within' if fw <= 60.0 else 'OVER'})")
