#!/usr/bin/env python3
"""Draw the seed beam's work-precision diagram from bench/bench_work_precision.cpp's CSV.

  python3 scripts/plot_work_precision.py WORK_PRECISION.csv docs/work_precision.png

Needs python3-matplotlib (Debian; `bash scripts/setup.sh plots` installs it). One panel per spin rate: wall
time of the whole analysis against the largest tip-displacement error over 0-1 s, one marker per
discretization (elements x order) and one colour per integrator, dt = 1e-3 s joined by a line per
integrator. BeamDyn's figures quoted in issue 11 (one 9-node element, generalized-alpha rho_inf = 0.5,
dt = 1e-3: within 3.7 mm of its converged run, 3.8x slower than rotorsim's seed settings) are marked.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    rows = [r for r in csv.DictReader(open(src)) if r["ok"] == "yes"]
    omegas = sorted({float(r["omega_rad_s"]) for r in rows})
    colours = {"bdf2": "tab:red", "generalized_alpha": "tab:orange", "esdirk3": "tab:blue", "esdirk4": "tab:green"}
    markers = "os^vD<>phx*+XdP8H"
    meshes = sorted({(int(r["elements"]), int(r["order"])) for r in rows}, key=lambda m: (m[1], m[0]))
    fig, axes = plt.subplots(1, len(omegas), figsize=(6.5 * len(omegas), 5.2), squeeze=False)
    for ax, om in zip(axes[0], omegas):
        sub = [r for r in rows if float(r["omega_rad_s"]) == om]
        for r in sub:
            err = max(float(r["err_u1_mm"]), float(r["err_u2_mm"]), float(r["err_u3_mm"]))
            m = (int(r["elements"]), int(r["order"]))
            dt = float(r["dt_s"])
            ax.loglog(float(r["wall_ms"]), err, markers[meshes.index(m) % len(markers)],
                      color=colours.get(r["integrator"], "k"), alpha=1.0 if dt == 1e-3 else 0.35,
                      markersize=7 if dt == 1e-3 else 4)
        # seed settings and BeamDyn (issue 11): seed 10 x 1 BDF2 at dt 1e-3 is the baseline time
        seed = [r for r in sub if r["integrator"] == "bdf2" and r["elements"] == "10" and r["order"] == "1"
                and float(r["dt_s"]) == 1e-3]
        if seed:
            t_seed = float(seed[0]["wall_ms"])
            ax.loglog(3.8 * t_seed, 3.7, "k*", markersize=14)
            ax.annotate("BeamDyn (issue 11)", (3.8 * t_seed, 3.7), textcoords="offset points", xytext=(6, 6))
        default = [r for r in sub if r["integrator"] == "esdirk3" and r["elements"] == "2" and r["order"] == "3"
                   and float(r["dt_s"]) == 1e-3]
        if default:
            d = default[0]
            e = max(float(d["err_u1_mm"]), float(d["err_u2_mm"]), float(d["err_u3_mm"]))
            ax.annotate("default: 2 x order 3, esdirk3", (float(d["wall_ms"]), e), textcoords="offset points",
                        xytext=(-40, -22), arrowprops=dict(arrowstyle="->", lw=0.8))
        if seed:
            ax.annotate("seed: 10 x order 1, bdf2", (t_seed, float(seed[0]["err_u3_mm"])), textcoords="offset points",
                        xytext=(-30, 14), arrowprops=dict(arrowstyle="->", lw=0.8))
        ax.axhline(1.0, color="grey", lw=0.8, ls="--")
        ax.axvline(40.0, color="grey", lw=0.8, ls=":")
        ax.set_xlabel("wall time of the analysis (ms)")
        ax.set_ylabel("max tip displacement error over 0-1 s (mm)")
        ax.set_title(f"seed beam, Omega = {om:g} rad/s")
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], color=c, marker="o", ls="", label=k) for k, c in colours.items()]
    handles += [plt.Line2D([], [], color="k", marker=markers[i % len(markers)], ls="", label=f"{n} x order {p}")
                for i, (n, p) in enumerate(meshes)]
    fig.legend(handles=handles, loc="center right", fontsize=8)
    fig.text(0.01, 0.01, "large markers: dt = 1e-3 s (the seed's); small: 2e-3 and 5e-4. Dashed: 1 mm target; "
             "dotted: 40 ms target.", fontsize=8)
    fig.tight_layout(rect=(0, 0.03, 0.86, 1))
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
