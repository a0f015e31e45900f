#!/usr/bin/python3
"""Table and plot of the beam example: midspan stress by MDM and MAM against the closed form.

Usage: beam_summary.py RUN_DIR CASE [CASE ...]
Reads RUN_DIR/CASE/stress.csv (flexstress-recover) and RUN_DIR/CASE/exact.csv
(flexstress-beam-exact); writes RUN_DIR/summary.txt and RUN_DIR/beam.png.
"""
import csv
import os
import sys


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    return {name: [r[k] for r in data] for k, name in enumerate(header)}


def main():
    run_dir, cases = sys.argv[1], sys.argv[2:]
    lines = ["Beam example: midspan top-fibre stress, 3 modes, max-norm error over 5 periods of mode 1",
             "relative to max |exact| (continuum closed form).", "",
             f"{'case':<16}{'max|exact| MPa':>16}{'MDM error':>12}{'MAM error':>12}{'MAM gain':>10}"]
    series = {}
    for case in cases:
        s = read_csv(os.path.join(run_dir, case, "stress.csv"))
        e = read_csv(os.path.join(run_dir, case, "exact.csv"))
        exact, mam, mdm = e["mid/exact/sxx"], s["mid/mam/sxx"], s["mid/mdm/sxx"]
        peak = max(abs(x) for x in exact)
        err_mam = max(abs(a - b) for a, b in zip(mam, exact)) / peak
        err_mdm = max(abs(a - b) for a, b in zip(mdm, exact)) / peak
        lines.append(f"{case:<16}{peak / 1e6:>16.3f}{err_mdm:>12.2e}{err_mam:>12.2e}{err_mdm / err_mam:>9.1f}x")
        series[case] = (s["t_s"], exact, mdm, mam)
    text = "\n".join(lines) + "\n"
    summary = os.path.join(run_dir, "summary.txt")
    with open(summary + ".partial", "w") as f:  # renamed when complete: no half-written summary
        f.write(text)
    os.replace(summary + ".partial", summary)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("beam_summary: matplotlib missing, no plot", file=sys.stderr)
        return
    fig, axes = plt.subplots(len(cases) // 2 + len(cases) % 2, 2, figsize=(12, 3 * ((len(cases) + 1) // 2)),
                             squeeze=False)
    for ax, case in zip(axes.flat, cases):
        t, exact, mdm, mam = series[case]
        ax.plot(t, [x / 1e6 for x in exact], "k-", lw=2.0, label="exact (continuum)")
        ax.plot(t, [x / 1e6 for x in mdm], "r--", lw=1.0, label="MDM, 3 modes")
        ax.plot(t, [x / 1e6 for x in mam], "b-", lw=1.0, label="MAM, 3 modes")
        ax.set_title(case)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("sxx midspan top [MPa]")
        ax.grid(True, alpha=0.3)
    axes.flat[0].legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "beam.png"), dpi=90)
    print(f"beam_summary: wrote {os.path.join(run_dir, 'beam.png')}", file=sys.stderr)


if __name__ == "__main__":
    main()
