#!/usr/bin/python3
"""The results table of the spatial four-bar: peak, trough and range of every point's stress over
the last crank cycle by MAM, MDM and QSR, and, when reference stress files are given, each
method's error against them: max |method - reference| over the last cycle, as a fraction of the
reference's range there (the reference's MAM, or its nodal method for a nodal-beam reference, at
the points it has). A hot spot hot_<body>_<k> of the main stress file is matched with the
fixed point hs_<body>_<k> of the other files. Optionally plots the histories (--plot).

    summary.py --main stress.h5 --qsr stress_qsr.h5 [--reference NAME=stress_ref.h5 ...]
               [--cycle-steps 360] [--plot spatial.png --plot-points a,b,c,d] [--title T]
"""
import argparse

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        names = [n.decode() for n in f["points"][()]]
        names = ["hs_" + n[4:] if n.startswith("hot_") else n for n in names]
        quantities = [q.decode() for q in f["point_quantities"][()]]
        methods = [m.decode() for m in f["methods"][()]]
        data = {m: f[m]["stress_Pa"][()] for m in methods}
        t = f["time_s"][()]
        residual = f["equilibrium/residual"][()] if "equilibrium" in f else None
        bodies = [b.decode() for b in f["equilibrium/bodies"][()]] if "equilibrium" in f else []
    return dict(names=names, quantities=quantities, data=data, t=t, residual=residual, bodies=bodies)


def reference_method(run):
    # A reference's own answer: its MAM, or the nodal beams' method of a nodal reference.
    return "nodal" if "nodal" in run["data"] else "mam"


def column(run, method, name, n):
    if name not in run["names"] or method not in run["data"]:
        return None
    return run["data"][method][-n:, run["names"].index(name)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--main", required=True, help="stress file with MAM and MDM (and the hot spots)")
    ap.add_argument("--qsr", required=True, help="stress file of the rigid-link trajectory")
    ap.add_argument("--reference", action="append", default=[], metavar="NAME=FILE",
                    help="a reference stress file (its MAM, or its nodal method, is the reference)")
    ap.add_argument("--cycle-steps", type=int, default=360, help="output steps per crank cycle")
    ap.add_argument("--plot")
    ap.add_argument("--plot-points", default="hs_coupler_1,coupler_mid_z,coupler_near_B,hs_follower_1")
    ap.add_argument("--title", default="spatial four-bar")
    a = ap.parse_args()
    n = a.cycle_steps + 1
    main_run, qsr = load(a.main), load(a.qsr)
    refs = []
    for r in a.reference:
        name, path = r.rsplit("=", 1)
        refs.append((name, load(path)))
    methods = [("MAM", main_run, "mam"), ("MDM", main_run, "mdm"), ("QSR", qsr, "qsr")]
    print("Stress over the last crank cycle (%d steps), MPa: max / min / range" % n)
    header = "| point | quantity | " + " | ".join(m for m, _, _ in methods) + " |"
    print(header)
    print("|" + "---|" * (2 + len(methods)))
    for i, name in enumerate(main_run["names"]):
        cells = []
        for _, run, m in methods:
            x = column(run, m, name, n)
            cells.append("-" if x is None else "%.3f / %.3f / %.3f" % (x.max() / 1e6, x.min() / 1e6, np.ptp(x) / 1e6))
        print("| %s | %s | %s |" % (name, main_run["quantities"][i], " | ".join(cells)))
    for ref_name, ref in refs:
        print("\nError against %s over the last cycle: max |method - reference| / range of the reference" % ref_name)
        print("| point | reference range, MPa | " + " | ".join(m for m, _, _ in methods) + " |")
        print("|" + "---|" * (2 + len(methods)))
        worst = {m: 0.0 for m, _, _ in methods}
        for name in main_run["names"]:
            r = column(ref, reference_method(ref), name, n)
            if r is None:
                continue
            cells = []
            for label, run, m in methods:
                x = column(run, m, name, n)
                e = np.abs(x - r).max() / np.ptp(r)
                worst[label] = max(worst[label], e)
                cells.append("%.2e" % e)
            print("| %s | %.3f | %s |" % (name, np.ptp(r) / 1e6, " | ".join(cells)))
        print("| worst | | " + " | ".join("%.2e" % worst[m] for m, _, _ in methods) + " |")
    if main_run["residual"] is not None:
        res = main_run["residual"]
        print("\nEquilibrium residual (METHOD.md §4), max over the run: " +
              ", ".join("%s %.2e" % (b, res[:, k].max()) for k, b in enumerate(main_run["bodies"])))
    if a.plot:
        plot(a, main_run, qsr, refs, n)


def plot(a, main_run, qsr, refs, n):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    points = [p for p in a.plot_points.split(",") if p in main_run["names"]]
    angle = np.linspace(0.0, 360.0, n)
    fig, axes = plt.subplots(len(points), 1, figsize=(7.0, 2.0 * len(points) + 0.6), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, name in zip(axes, points):
        q = main_run["quantities"][main_run["names"].index(name)]
        for label, run, m, style in (("MAM", main_run, "mam", "-"), ("MDM", main_run, "mdm", "--"), ("QSR", qsr, "qsr", ":")):
            x = column(run, m, name, n)
            ax.plot(angle, x / 1e6, style, lw=1.3, label=label)
        for ref_name, ref in refs[-1:]:
            r = column(ref, reference_method(ref), name, n)
            if r is not None:
                ax.plot(angle, r / 1e6, "k-", lw=0.6, alpha=0.7, label=ref_name)
        ax.set_ylabel("%s\n%s, MPa" % (name, q), fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=4, loc="best")
    axes[-1].set_xlabel("crank angle over the last cycle, deg")
    axes[-1].set_xlim(0, 360)
    fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=80)


if __name__ == "__main__":
    main()
