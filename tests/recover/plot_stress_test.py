#!/usr/bin/python3
"""scripts/plot_stress.py on stress files, as a subprocess (ctest: recover.plot_stress).

1. A beam stress file made by the real tools, as in Makefile.pipeline (flexstress-fea modes and
   influence on pipelines/beam/beam.toml, flexstress-sim on scenes/step.toml, flexstress-recover
   with pipelines/beam/points.toml: points mid and quarter, methods mam and mdm). Plotted in
   full, with --points quarter --methods mdm --pa --title, and through the importable plot().
   Each PNG: exit 0, the PNG signature, the IHDR pixel size that the script's image_size_px()
   gives for the number of points, more than 2 % of the pixels non-white, the colour of each
   plotted method in every subplot (below the legend) and no colour of a method left out; no
   *.partial-* file left.
2. Errors: an unknown point (named in stderr with the points of the file), an unknown method, a
   missing file, a file that is not HDF5, a modes file: non-zero exit, the message, no PNG (an old
   PNG at the output name removed too) and no temporary file.
3. A synthetic version-2 stress file written with h5py (docs/file-formats.md §5) with 10 points and
   all six methods: without --points the plot is refused (more than 8 points, pointing to
   --points); with three points every method's colour is in every subplot. A version-3 file
   (common/stress_file.cpp: the same datasets plus optional diagnostics groups) is plotted too.
Usage: plot_stress_test.py BIN_DIR  (run from anywhere; prints the elapsed times).
"""
import glob
import importlib.util
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPT = os.path.join(ROOT, "scripts", "plot_stress.py")
BEAM = os.path.join(ROOT, "pipelines", "beam")
PY = sys.executable or "/usr/bin/python3"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

failures = []


def check(condition, message):
    """Record a failed check (not `assert`: it must also fail under python -O)."""
    if condition:
        print(f"  ok: {message}")
    else:
        print(f"  FAIL: {message}")
        failures.append(message)
    return condition


def load_script():
    spec = importlib.util.spec_from_file_location("plot_stress", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run(cmd, what):
    t0 = time.monotonic()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"{what} failed (exit {r.returncode}): {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    print(f"  {what}: {time.monotonic() - t0:.2f} s")
    return r


def plot_cli(*args):
    return subprocess.run([PY, SCRIPT, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def make_beam_stress(bin_dir, work):
    fea, sim, recover = (os.path.join(bin_dir, n) for n in ("flexstress-fea", "flexstress-sim", "flexstress-recover"))
    for exe in (fea, sim, recover):
        if not os.access(exe, os.X_OK):
            sys.exit(f"{exe}: not found or not executable (build the project first)")
    model, points = os.path.join(BEAM, "beam.toml"), os.path.join(BEAM, "points.toml")
    modes, influence = os.path.join(work, "modes.h5"), os.path.join(work, "influence.h5")
    trajectory, stress = os.path.join(work, "trajectory.h5"), os.path.join(work, "stress.h5")
    run([fea, "modes", "--model", model, "-o", modes, "-q"], "flexstress-fea modes")
    run([fea, "influence", "--model", model, "--modes", modes, "-o", influence, "-q"], "flexstress-fea influence")
    run([sim, "--scene", os.path.join(BEAM, "scenes", "step.toml"), "--modes", f"beam={modes}", "-o", trajectory,
         "-q"], "flexstress-sim (step)")
    run([recover, "--trajectory", trajectory, "--influence", influence, "--points", points, "-o", stress, "-q"],
        "flexstress-recover")
    return stress, modes


def write_synthetic_stress(path, n_points, methods, n_t=400, version=2):
    """A stress file as common/stress_file.cpp writes it (docs/file-formats.md §5); version 3 adds
    the optional groups of the diagnostics (/point_locations, /mam_mdm, /fatigue/<method>)."""
    text = h5py.string_dtype("utf-8")
    t = np.linspace(0.0, 0.5, n_t)
    names = [f"p{k + 1}" for k in range(n_points)]
    with h5py.File(path, "w") as f:
        f.attrs.create("schema", "flexstress.stress", dtype=text)
        f.attrs.create("schema_version", version, dtype="<i8")
        f.attrs.create("created_by", "plot_stress_test.py", dtype=text)
        f.attrs.create("options", "methods = " + ",".join(methods), dtype=text)
        f.attrs.create("summary.methods", ",".join(methods), dtype=text)
        f.attrs.create("summary.n_points", str(n_points), dtype=text)
        f.attrs.create("summary.n_steps", str(n_t), dtype=text)
        f.create_dataset("time_s", data=t, dtype="<f8").attrs.create("unit", "s", dtype=text)
        f.create_dataset("points", data=names, dtype=text)
        bodies = ["beam" if k % 2 == 0 else "coupler" for k in range(n_points)]
        f.create_dataset("point_bodies", data=bodies, dtype=text)
        f.create_dataset("point_quantities", data=["sxx" if k % 2 == 0 else "vonmises" for k in range(n_points)],
                         dtype=text)
        f.create_dataset("methods", data=list(methods), dtype=text)
        for m_index, m in enumerate(methods):
            f.create_group(m)
            s = np.array([[20e6 * np.sin(2 * np.pi * (p + 1) * 2.0 * t_ + 0.5 * m_index) + 1e6 * m_index
                           for p in range(n_points)] for t_ in t])
            f.create_dataset(f"{m}/stress_Pa", data=s, dtype="<f8").attrs.create("unit", "Pa", dtype=text)
        if version >= 3:
            f.create_dataset("point_locations", data=[f"element {k + 1}, xi 1" for k in range(n_points)], dtype=text)
            f.create_group("mam_mdm")
            for name, unit in (("max_abs_difference_Pa", "Pa"), ("time_s", "s"), ("mam_range_Pa", "Pa")):
                f.create_dataset(f"mam_mdm/{name}", data=np.ones(n_points)).attrs.create("unit", unit, dtype=text)
            g = f.create_group("fatigue").create_group(methods[0])
            g.attrs.create("spec", "synthetic", dtype=text)
            for name in ("damage", "max_range_Pa", "equivalent_range_Pa", "cycles"):
                g.create_dataset(name, data=np.ones(n_points))
    return names


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if len(head) < 24 or head[:8] != PNG_SIGNATURE or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def colour_mask(image, hex_colour, tol=0.02):
    rgb = np.array([int(hex_colour[i:i + 2], 16) / 255.0 for i in (1, 3, 5)])
    return np.all(np.abs(image[:, :, :3] - rgb) <= tol, axis=2)


def check_png(ps, path, n_points, plotted, left_out=(), label=""):
    """The PNG at path: signature, pixel size, not blank, method colours in each subplot."""
    print(f"- {label}")
    if not check(os.path.isfile(path), f"{os.path.basename(path)} exists"):
        return
    with open(path, "rb") as f:
        check(f.read(8) == PNG_SIGNATURE, "starts with the PNG signature")
    expected = ps.image_size_px(n_points)
    size = png_size(path)
    check(size == tuple(expected), f"IHDR size {size} == image_size_px({n_points}) = {tuple(expected)}")
    import matplotlib.image

    image = matplotlib.image.imread(path)
    check(image.shape[:2] == (expected[1], expected[0]), f"decoded shape {image.shape[:2]} matches")
    non_white = np.any(image[:, :, :3] < 0.98, axis=2).mean()
    check(non_white > 0.02, f"{100 * non_white:.1f} % of the pixels non-white (> 2 %)")
    # Subplot bands below the figure title and legend (HEADER_PX rows): the lines themselves.
    for m in plotted:
        colour = ps.method_style(m)["color"]
        in_legend = colour_mask(image[:ps.HEADER_PX], colour).sum()
        check(in_legend > 0, f"{m} ({colour}) in the legend")
        counts = []
        for p in range(n_points):
            top = ps.HEADER_PX + p * ps.ROW_PX
            counts.append(int(colour_mask(image[top:top + ps.ROW_PX], colour).sum()))
        check(min(counts) >= 100, f"{m} line in every subplot: {counts} pixels of {colour}")
    for m in left_out:
        colour = ps.method_style(m)["color"]
        n = int(colour_mask(image, colour).sum())
        check(n == 0, f"{m} ({colour}) left out: {n} pixels")
    check(not glob.glob(os.path.join(os.path.dirname(path), "*.partial-*")), "no temporary file left")


def check_error(args, out_png, must_contain, label):
    print(f"- {label}")
    r = plot_cli(*args, "-o", out_png)
    check(r.returncode != 0, f"non-zero exit ({r.returncode})")
    for text in must_contain:
        check(text in r.stderr, f"stderr names {text!r}: {r.stderr.strip()}")
    check(not os.path.exists(out_png), "no PNG left behind")
    check(not glob.glob(os.path.join(os.path.dirname(out_png), "*.partial-*")), "no temporary file left")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_stress_test.py BIN_DIR")
    bin_dir = os.path.abspath(sys.argv[1])
    t_start = time.monotonic()
    ps = load_script()
    colours = [ps.method_style(m)["color"] for m in ("mam", "mdm", "qsr", "mam_kg", "qsr_kg", "nodal")]
    check(len(set(colours)) == 6, "six distinct method colours")
    work = tempfile.mkdtemp(prefix="plot_stress_test.")
    try:
        print("stress file from the beam pipeline:")
        stress, modes = make_beam_stress(bin_dir, work)
        t_tools = time.monotonic() - t_start

        out = os.path.join(work, "plots", "sub")  # missing directories are created
        full = os.path.join(out, "beam.png")
        t0 = time.monotonic()
        r = plot_cli(stress, "-o", full)
        print(f"  plot_stress.py (2 points, mam and mdm): {time.monotonic() - t0:.2f} s")
        check(r.returncode == 0, f"exit 0 (stderr: {r.stderr.strip()!r})")
        check_png(ps, full, 2, ["mam", "mdm"], label="both points, all methods")

        one = os.path.join(out, "quarter.png")
        r = plot_cli(stress, "-o", one, "--points", "quarter", "--methods", "mdm", "--pa", "--title", "quarter, MDM")
        check(r.returncode == 0, f"exit 0 (stderr: {r.stderr.strip()!r})")
        check_png(ps, one, 1, ["mdm"], left_out=["mam"], label="--points quarter --methods mdm --pa --title")

        again = os.path.join(out, "api.png")
        returned = ps.plot(stress, again, points=["mid", "quarter"], methods=["mam"], title="plot()")
        check(returned == again, "plot() returns the PNG path")
        check_png(ps, again, 2, ["mam"], left_out=["mdm"], label="plot(..., points=[mid, quarter], methods=[mam])")

        errors = os.path.join(work, "errors")
        os.makedirs(errors)
        stale = os.path.join(errors, "stale.png")
        shutil.copy(full, stale)
        check_error([stress, "--points", "mid,no_such_point"], stale, ["no_such_point", "mid", "quarter"],
                    "unknown point (an old PNG at the output name)")
        check_error([stress, "--methods", "mam,qsr"], os.path.join(errors, "m.png"), ["qsr", "mam", "mdm"],
                    "unknown method")
        check_error([os.path.join(work, "missing.h5")], os.path.join(errors, "x.png"), ["missing.h5", "not found"],
                    "missing stress file")
        text_file = os.path.join(work, "points.toml")
        shutil.copy(os.path.join(BEAM, "points.toml"), text_file)
        check_error([text_file], os.path.join(errors, "t.png"), ["points.toml", "not an HDF5 file"], "not HDF5")
        check_error([modes], os.path.join(errors, "modes.png"), ["flexstress.modes", "flexstress.stress"],
                    "a modes file, not a stress file")

        print("synthetic stress file (h5py), 10 points, six methods:")
        methods = ["mam", "mdm", "qsr", "mam_kg", "qsr_kg", "nodal"]
        synthetic = os.path.join(work, "synthetic.h5")
        names = write_synthetic_stress(synthetic, 10, methods)
        check_error([synthetic], os.path.join(errors, "many.png"), ["10 points", "--points", "p10"],
                    "10 points without --points")
        three = os.path.join(work, "three.png")
        r = plot_cli(synthetic, "-o", three, "--points", ",".join(names[:3]), "--mpa")
        check(r.returncode == 0, f"exit 0 (stderr: {r.stderr.strip()!r})")
        check_png(ps, three, 3, methods, label="three points, six methods")

        print("synthetic version-3 stress file (with the optional diagnostics groups), 2 points:")
        v3 = os.path.join(work, "v3.h5")
        write_synthetic_stress(v3, 2, ["mam", "mdm"], version=3)
        v3_png = os.path.join(work, "v3.png")
        r = plot_cli(v3, "-o", v3_png)
        check(r.returncode == 0, f"exit 0 (stderr: {r.stderr.strip()!r})")
        check_png(ps, v3_png, 2, ["mam", "mdm"], left_out=["qsr", "nodal"], label="version 3, mam and mdm")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    total = time.monotonic() - t_start
    print(f"time: {total:.1f} s in all ({t_tools:.1f} s making the beam stress file)")
    if failures:
        print(f"{len(failures)} check(s) failed:\n  " + "\n  ".join(failures))
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
