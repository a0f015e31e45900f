#!/usr/bin/env python3
"""Collect every variant of a sweep into one table (docs/sweeps.md).

  /usr/bin/python3 scripts/sweep_aggregate.py runs/sweeps/fourbar_speed

Reads DIR/index.json (from sweep_plan.py) and each variant's stress files; writes
- DIR/aggregate.csv: one row per variant: its parameters, status (ok, failed, not run), the
  error message of a failed stage, and per point and method the peak, trough and range (and the
  fatigue damage when the stress file has it), and the model-adequacy recommendation per body.
  It holds no timings, so two runs of the same sweep (make -j, Slurm) give the same bytes;
- DIR/timings.csv: the stage times each tool recorded (they differ from run to run);
- DIR/aggregate.h5: the same table as datasets;
- DIR/sweep.png: with one swept parameter, the stress range against it per point and method
  (for the four-bar's crank speed: the critical-speed map, where resonances with crank harmonics
  show).
"""
import glob
import json
import os
import sys

import h5py
import numpy as np


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def first_error(log_path):
    with open(log_path, errors="replace") as f:
        lines = [l.strip() for l in f if l.strip()]
    for l in lines:
        if "error:" in l:
            return l
    return lines[-1] if lines else "failed (empty log)"


def stress_figures(path, methods, from_fraction):
    """{(point, method): (peak, trough, range, damage or nan)}, adequacy string, seconds."""
    out = {}
    with h5py.File(path, "r") as f:
        t = f["time_s"][()]
        first = int(np.searchsorted(t, t[0] + from_fraction * (t[-1] - t[0])))
        points = [text(p) for p in f["points"][()]]
        stored = [text(m) for m in f["methods"][()]]
        for m in stored:
            label = methods.get(m, m)
            s = f[m]["stress_Pa"][()][first:]
            damage = f[f"fatigue/{m}/damage"][()] if f"fatigue/{m}" in f else None
            for k, p in enumerate(points):
                out[(p, label)] = (s[:, k].max(), s[:, k].min(), s[:, k].max() - s[:, k].min(),
                                   damage[k] if damage is not None else float("nan"))
        adequacy = ";".join(f"{key.split('.')[2]}:{text(v)}" for key, v in sorted(f.attrs.items())
                            if key.startswith("summary.adequacy.") and key.endswith(".recommended"))
        seconds = float(text(f.attrs.get("summary.seconds", "nan")))
    return out, adequacy, seconds


def seconds_of(path):
    try:
        with h5py.File(path, "r") as f:
            return float(text(f.attrs.get("summary.seconds", "nan")))
    except OSError:
        return float("nan")


def write_atomic(path, write):
    tmp = f"{path}.partial-{os.getpid()}"
    write(tmp)
    os.replace(tmp, path)


def writer_is_gone(pid, path):
    """No process has the pid, or the one that has it started after the file was written (pids wrap)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        return False
    try:
        with open(f"/proc/{pid}/stat") as f:
            start_ticks = int(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/stat") as f:
            boot = next(int(l.split()[1]) for l in f if l.startswith("btime"))
    except (OSError, StopIteration, IndexError, ValueError):
        return False
    return boot + start_ticks / os.sysconf("SC_CLK_TCK") > os.path.getmtime(path) + 1.0


def remove_dead_partials(d):
    """Temporary files of killed runs (e.g. sweep_run.sh killed after its stage finished)."""
    for path in glob.glob(os.path.join(d, "**", "*.partial-*"), recursive=True):
        pid = path.rsplit(".partial-", 1)[1]
        if pid.isdigit() and int(pid) != os.getpid() and writer_is_gone(int(pid), path):
            os.remove(path)


def main():
    d = sys.argv[1]
    remove_dead_partials(d)
    with open(os.path.join(d, "index.json")) as f:
        meta = json.load(f)
    params = meta["parameters"]
    from_fraction = float(meta.get("from_fraction", 0.0))
    rows, timings, columns = [], [], []
    for v in meta["variants"]:
        vdir = os.path.join(d, v["dir"])
        logs = []
        for stage_dir in v["stages"]["fea"] + v["stages"]["sim"] + [v["dir"]]:
            logs += sorted(glob.glob(os.path.join(d, stage_dir, "*.err")))
        figures, adequacy, status, error = {}, "", "ok", ""
        missing = [o for o in v["outputs"] if not os.path.exists(os.path.join(d, o))]
        if missing:
            status = "failed" if logs else "not run"
            error = first_error(logs[0]) if logs else ""
        else:
            for o in v["outputs"]:
                labels = {"mam": "qsr"} if o.endswith("stress_qsr.h5") else {}
                fig, ad, _ = stress_figures(os.path.join(d, o), labels, from_fraction)
                figures.update(fig)
                adequacy = adequacy or ad
        for key in figures:
            if key not in columns:
                columns.append(key)
        rows.append((v, status, error, figures, adequacy))
        stage_seconds = {"fea_modes": sum(seconds_of(os.path.join(d, s, "modes.h5")) for s in v["stages"]["fea"]),
                         "fea_influence": sum(seconds_of(os.path.join(d, s, "influence.h5")) for s in v["stages"]["fea"]),
                         "sim": sum(seconds_of(os.path.join(d, s, "trajectory.h5")) for s in v["stages"]["sim"]),
                         "recover": sum(seconds_of(os.path.join(d, o)) for o in v["outputs"])}
        timings.append((v["name"], stage_seconds))
    columns.sort(key=lambda pm: (pm[0], ["mam", "mdm", "qsr"].index(pm[1]) if pm[1] in ("mam", "mdm", "qsr") else 9))

    header = ["variant"] + params + ["status", "error", "adequacy"]
    for p, m in columns:
        header += [f"{p}/{m}/peak_Pa", f"{p}/{m}/trough_Pa", f"{p}/{m}/range_Pa", f"{p}/{m}/damage"]

    def csv_write(tmp):
        with open(tmp, "w") as f:
            f.write(",".join(header) + "\n")
            for v, status, error, figures, adequacy in rows:
                cells = [v["name"]] + [repr(v["values"][p]) if isinstance(v["values"][p], float) else str(v["values"][p])
                                       for p in params]
                cells += [status, '"' + error.replace('"', "'") + '"' if error else "", adequacy]
                for key in columns:
                    cells += ["%.9g" % x if key in figures else "" for x in (figures.get(key) or (0, 0, 0, 0))]
                f.write(",".join(cells) + "\n")

    write_atomic(os.path.join(d, "aggregate.csv"), csv_write)

    def timings_write(tmp):
        with open(tmp, "w") as f:
            f.write("variant,fea_modes_s,fea_influence_s,sim_s,recover_s\n")
            for name, s in timings:
                f.write(name + "," + ",".join("%.4g" % s[k] for k in ("fea_modes", "fea_influence", "sim", "recover")) + "\n")

    write_atomic(os.path.join(d, "timings.csv"), timings_write)

    def h5_write(tmp):
        with h5py.File(tmp, "w") as f:
            f.attrs["schema"] = "flexstress.sweep"
            f.attrs["schema_version"] = 1
            f["variants"] = np.array([r[0]["name"] for r in rows], dtype=h5py.string_dtype())
            f["status"] = np.array([r[1] for r in rows], dtype=h5py.string_dtype())
            f["error"] = np.array([r[2] for r in rows], dtype=h5py.string_dtype())
            g = f.create_group("parameters")
            for p in params:
                vals = [r[0]["values"][p] for r in rows]
                g[p] = np.array(vals, dtype=float) if all(isinstance(x, (int, float)) for x in vals) else \
                    np.array([str(x) for x in vals], dtype=h5py.string_dtype())
            for p, m in columns:
                a = np.array([r[3].get((p, m), (np.nan,) * 4) for r in rows], dtype=float)
                grp = f.require_group(f"points/{p}/{m}")
                for k, name in enumerate(("peak_Pa", "trough_Pa", "range_Pa", "damage")):
                    grp[name] = a[:, k]

    write_atomic(os.path.join(d, "aggregate.h5"), h5_write)

    ok = [r for r in rows if r[1] == "ok"]
    if len(params) == 1 and ok and all(isinstance(r[0]["values"][params[0]], (int, float)) for r in ok):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        points = sorted({p for p, _ in columns})
        fig, axes = plt.subplots(len(points), 1, figsize=(8, 2.8 * len(points)), sharex=True, squeeze=False)
        styles = {"mam": ("tab:blue", "-"), "mdm": ("tab:red", "--"), "qsr": ("tab:green", "-.")}
        for ax, p in zip(axes[:, 0], points):
            for m in [m for q, m in columns if q == p]:
                xs = [r[0]["values"][params[0]] for r in ok if (p, m) in r[3]]
                ys = [r[3][(p, m)][2] / 1e6 for r in ok if (p, m) in r[3]]
                c, ls = styles.get(m, ("k", ":"))
                ax.plot(xs, ys, color=c, linestyle=ls, marker="o", markersize=3, label=m)
            ax.set_ylabel(f"{p}\nrange [MPa]")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper left")
        axes[-1, 0].set_xlabel(params[0])
        fig.suptitle(f"{meta['name']}: stress range per variant ({len(ok)} of {len(rows)} ok)")
        fig.tight_layout()
        write_atomic(os.path.join(d, "sweep.png"), lambda tmp: fig.savefig(tmp, dpi=110, format="png"))
    n_failed = sum(r[1] == "failed" for r in rows)
    n_missing = sum(r[1] == "not run" for r in rows)
    print(f"sweep_aggregate.py: {len(rows)} variants: {len(ok)} ok, {n_failed} failed, {n_missing} not run "
          f"-> {d}/aggregate.csv, aggregate.h5, timings.csv" + (", sweep.png" if len(params) == 1 and ok else ""),
          file=sys.stderr)


if __name__ == "__main__":
    main()
