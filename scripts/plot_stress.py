#!/usr/bin/python3
"""Plot the stress histories of a flexstress-recover stress file (`flexstress.stress`) as a PNG.

One subplot per stress point (stacked, shared time axis, at most MAX_POINTS of them), one line
per recovery method, with the same colour and line style for a method in every plot (mam, mdm,
qsr, mam_kg, qsr_kg, nodal). Each subplot is titled with the point's name and body; its y label
is the point's quantity (/point_quantities: sxx, vonmises, ...) in MPa (--pa: in Pa, as stored).
Layout of the file: docs/file-formats.md §5 and common/stress_file.cpp. Versions 1 to 3 are
read; only /time_s, /points, /point_bodies, /point_quantities, /methods and /<method>/stress_Pa
(version 1: /<method>/sxx_Pa, quantity sxx) are used.

Usage:
  plot_stress.py STRESS.h5 -o PLOT.png [--points NAME,...] [--methods mam,mdm,...]
                 [--title TEXT] [--mpa | --pa]
Example:
  /usr/bin/python3 scripts/plot_stress.py runs/beam/step/stress.h5 -o runs/beam/step/stress.png \\
      --points mid --methods mam,mdm --title "beam, step load"

The image is IMAGE_WIDTH_PX wide and image_size_px(n_points)[1] high. Like the flexstress tools
(docs/file-formats.md §1.7), the script first removes an old file at the output name, writes the
PNG as PLOT.png.partial-<pid> in the same directory and renames it to PLOT.png when complete: a
failed run leaves no PNG behind. Errors go to stderr with exit status 1 (2 for bad usage).

From Python: plot(stress_path, png_path, points=None, methods=None, title=None) writes the PNG and
raises PlotError (a ValueError) on a bad file or selection.
"""
import argparse
import os
import sys

import numpy as np

SCHEMA = "flexstress.stress"
VERSIONS = (1, 2, 3)  # 3: optional diagnostics groups besides the same /<method>/stress_Pa
MAX_POINTS = 8

# Image geometry in pixels. Every figure dimension is a multiple of 25 px, so the size in inches
# (pixels / DPI) is exact in binary and the PNG has exactly these pixel sizes.
DPI = 100
IMAGE_WIDTH_PX = 1200
HEADER_PX = 100  # figure title and legend
ROW_PX = 250  # one subplot with its title
FOOTER_PX = 75  # time tick labels and x label
LEFT_PX, RIGHT_PX = 100, 25

# Fixed style per method: the same colour and line style in every plot.
METHOD_STYLES = {
    "mam": {"color": "#1f77b4", "linestyle": "-", "label": "MAM"},
    "mdm": {"color": "#d62728", "linestyle": "--", "label": "MDM"},
    "qsr": {"color": "#2ca02c", "linestyle": "-.", "label": "QSR"},
    "mam_kg": {"color": "#9467bd", "linestyle": "-", "label": "MAM stiffened (mam_kg)"},
    "qsr_kg": {"color": "#8c564b", "linestyle": ":", "label": "QSR stiffened (qsr_kg)"},
    "nodal": {"color": "#ff7f0e", "linestyle": "-", "label": "nodal beam"},
}
_OTHER_COLOURS = ["#7f7f7f", "#17becf", "#bcbd22", "#e377c2"]
LINE_WIDTH = 1.6

UNITS = {"MPa": 1e-6, "Pa": 1.0}


class PlotError(ValueError):
    """A stress file that cannot be plotted, or a bad choice of points or methods."""


def image_size_px(n_points):
    """(width, height) in pixels of the PNG for n_points subplots."""
    return IMAGE_WIDTH_PX, HEADER_PX + ROW_PX * n_points + FOOTER_PX


def method_style(name, index=0):
    """Colour, line style and legend label of a method (a grey-ish fallback for unknown names)."""
    if name in METHOD_STYLES:
        return dict(METHOD_STYLES[name])
    return {"color": _OTHER_COLOURS[index % len(_OTHER_COLOURS)], "linestyle": ":", "label": name}


def _strings(f, path, label):
    if path not in f or not hasattr(f[path], "shape"):
        raise PlotError(f"{label}: {path}: dataset missing (not a valid stress file)")
    values = f[path][()]
    values = np.atleast_1d(values)
    return [v.decode("utf-8") if isinstance(v, bytes) else str(v) for v in values]


def _attr_str(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return _attr_str(value[()])
    return str(value)


def read_stress_file(path):
    """Read a stress file (versions 1 and 2) into a dict; PlotError on anything unexpected."""
    import h5py

    if not os.path.exists(path):
        raise PlotError(f"{path}: file not found")
    if os.path.isdir(path):
        raise PlotError(f"{path}: is a directory, not a stress file")
    try:
        f = h5py.File(path, "r")
    except OSError:
        raise PlotError(f"{path}: not an HDF5 file (expected a stress file written by flexstress-recover)") from None
    with f:
        if "schema" not in f.attrs:
            raise PlotError(f"{path}: /: attribute 'schema' missing: not a flexstress file")
        schema = _attr_str(f.attrs["schema"])
        if schema != SCHEMA:
            raise PlotError(f"{path}: /: schema is '{schema}', expected '{SCHEMA}' "
                            "(not a stress file: give the output of flexstress-recover)")
        try:
            version = int(f.attrs.get("schema_version"))
        except (TypeError, ValueError):
            raise PlotError(f"{path}: /: attribute 'schema_version' missing or not an integer") from None
        if version not in VERSIONS:
            raise PlotError(f"{path}: /: schema_version is {version}, this script reads versions "
                            f"{VERSIONS[0]} to {VERSIONS[-1]}")
        if "time_s" not in f or not hasattr(f["time_s"], "shape"):
            raise PlotError(f"{path}: /time_s: dataset missing")
        time_s = np.asarray(f["time_s"][()], dtype=float).reshape(-1)
        points = _strings(f, "points", path)
        bodies = _strings(f, "point_bodies", path)
        if len(bodies) != len(points):
            raise PlotError(f"{path}: /point_bodies: expected {len(points)} entries (one per point), got {len(bodies)}")
        if version >= 2:
            quantities = _strings(f, "point_quantities", path)
            if len(quantities) != len(points):
                raise PlotError(f"{path}: /point_quantities: one quantity per point expected")
        else:
            quantities = ["sxx"] * len(points)
        methods = _strings(f, "methods", path)
        leaf = "stress_Pa" if version >= 2 else "sxx_Pa"
        stress = {}
        for m in methods:
            ds_path = f"{m}/{leaf}"
            if ds_path not in f:
                raise PlotError(f"{path}: /{ds_path}: dataset missing")
            a = np.asarray(f[ds_path][()], dtype=float)
            if a.ndim == 1 and len(points) == 1:
                a = a.reshape(-1, 1)
            if a.shape != (len(time_s), len(points)):
                raise PlotError(f"{path}: /{ds_path}: expected shape ({len(time_s)} x {len(points)}), "
                                f"got ({' x '.join(str(n) for n in a.shape)})")
            stress[m] = a
    if not points:
        raise PlotError(f"{path}: the file has no stress points")
    if not methods:
        raise PlotError(f"{path}: the file has no methods")
    if len(time_s) == 0:
        raise PlotError(f"{path}: /time_s: the file has no time steps")
    return {"path": path, "version": version, "time_s": time_s, "points": points, "bodies": bodies,
            "quantities": quantities, "methods": methods, "stress_Pa": stress}


def _choose(kind, wanted, present, path):
    """The entries of `wanted` (None: all of `present`), checked against `present`; no repeats."""
    if wanted is None:
        return list(present)
    if isinstance(wanted, str):
        wanted = wanted.split(",")
    chosen = []
    for w in (w.strip() for w in wanted):
        if not w:
            continue
        if w not in present:
            raise PlotError(f"unknown {kind} '{w}': {path} has the {kind}s {', '.join(present)}")
        if w not in chosen:
            chosen.append(w)
    if not chosen:
        raise PlotError(f"no {kind} chosen: {path} has the {kind}s {', '.join(present)}")
    return chosen


def _remove_quietly(path):
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def plot(stress_path, png_path, points=None, methods=None, title=None, unit="MPa"):
    """Plot the stress file `stress_path` into the PNG `png_path`; returns png_path.

    points, methods: lists of names (or comma-separated strings) to plot, in that order; None:
    all of those in the file (at most MAX_POINTS points). title: the figure title (default: the
    stress file's name). unit: "MPa" (default) or "Pa". Raises PlotError.
    """
    if unit not in UNITS:
        raise PlotError(f"unknown unit '{unit}': use one of {', '.join(UNITS)}")
    png_path = os.fspath(png_path)
    stress_path = os.fspath(stress_path)
    if os.path.exists(png_path) and os.path.exists(stress_path) and os.path.samefile(png_path, stress_path):
        raise PlotError(f"{png_path}: the output would overwrite the stress file")
    if os.path.isdir(png_path):
        raise PlotError(f"{png_path}: is a directory: give the name of the PNG file")
    _remove_quietly(png_path)  # a failed rerun leaves no stale plot (docs/file-formats.md §1.7)

    d = read_stress_file(stress_path)
    point_names = _choose("point", points, d["points"], stress_path)
    method_names = _choose("method", methods, d["methods"], stress_path)
    if len(point_names) > MAX_POINTS:
        shown = ", ".join(d["points"][:20]) + (", ..." if len(d["points"]) > 20 else "")
        raise PlotError(f"{len(point_names)} points to plot, at most {MAX_POINTS} fit in one plot: "
                        f"choose them with --points NAME,... ({stress_path} has the points {shown})")
    columns = [d["points"].index(name) for name in point_names]
    for m in method_names:
        bad = ~np.isfinite(d["stress_Pa"][m][:, columns])
        if bad.any():
            r, c = np.argwhere(bad)[0]
            raise PlotError(f"{stress_path}: /{m}/stress_Pa: non-finite value at row {r}, "
                            f"column {columns[c]} (point '{point_names[c]}')")

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    n = len(point_names)
    width_px, height_px = image_size_px(n)
    fig = Figure(figsize=(width_px / DPI, height_px / DPI), dpi=DPI, facecolor="white")
    FigureCanvasAgg(fig)
    fig.subplots_adjust(left=LEFT_PX / width_px, right=1 - RIGHT_PX / width_px,
                        top=1 - HEADER_PX / height_px, bottom=FOOTER_PX / height_px, hspace=0.3)
    axes = fig.subplots(n, 1, sharex=True, squeeze=False)[:, 0]
    scale = UNITS[unit]
    t = d["time_s"]
    handles = []
    for ax, name in zip(axes, point_names):
        p = d["points"].index(name)
        for k, m in enumerate(method_names):
            style = method_style(m, k)
            (line,) = ax.plot(t, d["stress_Pa"][m][:, p] * scale, color=style["color"],
                              linestyle=style["linestyle"], linewidth=LINE_WIDTH, label=style["label"])
            if ax is axes[0]:
                handles.append(line)
        ax.set_title(f"{name} (body {d['bodies'][p]})", fontsize="medium", loc="left")
        ax.set_ylabel(f"{d['quantities'][p]} [{unit}]")
        ax.grid(True, color="#dddddd", linewidth=0.6)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4), useOffset=False)
    axes[-1].set_xlabel("time [s]")
    if len(t) > 1 and t[-1] > t[0]:
        axes[-1].set_xlim(t[0], t[-1])
    fig.suptitle(title if title is not None else os.path.basename(stress_path),
                 y=1 - 12 / height_px, va="top", fontsize="large")
    fig.legend(handles, [h.get_label() for h in handles], loc="upper center",
               bbox_to_anchor=(0.5, 1 - 45 / height_px), ncol=len(handles), frameon=False)

    directory = os.path.dirname(os.path.abspath(png_path))
    os.makedirs(directory, exist_ok=True)
    temp = os.path.join(directory, f"{os.path.basename(png_path)}.partial-{os.getpid()}")
    try:
        # print_png draws the figure at its own size and dpi: no rcParams (savefig.bbox, dpi) apply.
        fig.canvas.print_png(temp, metadata={"Software": "flexstress scripts/plot_stress.py"})
        os.replace(temp, png_path)
    except BaseException:
        _remove_quietly(temp)
        raise
    return png_path


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="plot_stress.py", description="Plot the stress histories of a flexstress stress file as a PNG.")
    parser.add_argument("stress", metavar="STRESS.h5", help="stress file written by flexstress-recover")
    parser.add_argument("-o", "--output", metavar="PLOT.png", required=True, help="PNG to write")
    parser.add_argument("--points", metavar="NAME,...",
                        help=f"points to plot, in this order (default: all, at most {MAX_POINTS})")
    parser.add_argument("--methods", metavar="METHOD,...",
                        help="methods to plot (default: all in the file), e.g. mam,mdm")
    parser.add_argument("--title", metavar="TEXT", help="figure title (default: the stress file's name)")
    units = parser.add_mutually_exclusive_group()
    units.add_argument("--mpa", dest="unit", action="store_const", const="MPa",
                       help="stresses in MPa (the default)")
    units.add_argument("--pa", dest="unit", action="store_const", const="Pa", help="stresses in Pa, as stored")
    parser.set_defaults(unit="MPa")
    args = parser.parse_args(argv)
    try:
        plot(args.stress, args.output, points=args.points, methods=args.methods, title=args.title, unit=args.unit)
    except PlotError as e:
        print(f"plot_stress.py: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"plot_stress.py: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
