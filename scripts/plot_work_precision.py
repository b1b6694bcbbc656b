#!/usr/bin/env python3
"""Draw the seed beam's work-precision diagram from bench/bench_work_precision.cpp's CSV.

  python3 scripts/plot_work_precision.py WORK_PRECISION.csv docs/work_precision.png

Needs python3-matplotlib and python3-pandas (Debian; `bash scripts/setup.sh deps`). The chart itself is
rotorsim.plots.work_precision (python/rotorsim/plots.py, docs/plots.md); this script only saves it.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))

from rotorsim.plots import work_precision  # noqa: E402


def main(src, dst):
    work_precision(src).savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: python3 scripts/plot_work_precision.py WORK_PRECISION.csv OUT.png")
    main(sys.argv[1], sys.argv[2])
