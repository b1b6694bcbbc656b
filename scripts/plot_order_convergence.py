#!/usr/bin/env python3
"""Error against unknowns, order 1 refined in h against elements raised in p (bench/bench_order_convergence.cpp).

  rotorsim_bench_order_convergence > order_convergence.csv
  python3 scripts/plot_order_convergence.py order_convergence.csv docs/order_convergence.png

Needs python3-matplotlib (`bash scripts/setup.sh work-precision` installs it).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TITLES = {
    "elastica": "elastica k = 16: |w - w_ref| / L",
    "wright": "Wright's blade, Omega = 12: max rel. error flap/lag 1-3",
    "seed_beam": "seed beam, Omega = 10, 0-1 s: max |u3 - ref| (mm)",
}


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    problems = [p for p in TITLES if any(r["problem"] == p for r in rows)]
    fig, axes = plt.subplots(1, len(problems), figsize=(5.2 * len(problems), 4.4), squeeze=False)
    for ax, prob in zip(axes[0], problems):
        sub = [r for r in rows if r["problem"] == prob]
        h = [r for r in sub if r["order"] == "1"]
        p = [r for r in sub if r["order"] != "1"]
        ax.loglog([int(r["unknowns"]) for r in h], [float(r["error"]) for r in h], "o-", label="order 1, refined in h")
        ax.semilogy([int(r["unknowns"]) for r in p], [float(r["error"]) for r in p], "s-",
                    label=f"{p[0]['elements']} element(s), order raised" if p else "")
        for r in p:
            ax.annotate(f"p={r['order']}", (int(r["unknowns"]), float(r["error"])), textcoords="offset points",
                        xytext=(4, 4), fontsize=7)
        ax.set_xlabel("unknowns")
        ax.set_title(TITLES[prob], fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
