#!/usr/bin/python3
"""flexstress-recover on external trajectories (ctest: recover.external_trajectory).

The trajectory comes from scripts/write_external_trajectory.py, closed-form formulas for a
rocking, translating link (not flexstress-sim): the four-bar coupler's body model
(pipelines/fourbar/coupler.toml, pinned-pinned modes, planar case set), 3 of its 8 modes, 2 %
modal damping, pin forces at nodes 1 and 21, 256 samples per period of the fastest signal on a
jittered (non-uniform) grid. Its fingerprint and frequencies are read from the modes file that
`flexstress-fea modes` writes (h5py) and passed to the writer. Stress points: 4 points on elements
1, 5, 10 and 20 at xi = 0, 1, 1, 0.5, top and bottom fibres. Checked:

1. Layouts: (a) the HDF5 trajectory and (b) the CSV with every column give the same MAM and MDM
   stresses to 1e-12 of each point's range (%.17g in the CSV is a lossless round trip: in fact 0).
   Neither prints a derivation warning.
2. Derived rates: (c) the CSV without wd, ad, add (and without the moment columns) and (d) the HDF5
   without those datasets: a warning on stderr naming the file, what was derived and how; (c) and
   (d) agree to 1e-12; MDM is unchanged (it does not use rates); MAM is within a tolerance derived
   from the documented error bound of the differentiation (docs/file-formats.md §6.5: (2 pi/N)^5
   for a first and 2 (2 pi/N)^4 for a second derivative at N samples per period of the largest
   step, applied to each harmonic of each signal, times the stress of each case coefficient the
   derived rate enters, plus rounding). (e) the CSV without add only (add derived from the given
   ad): within its own bound. To show that the tolerance is tight enough to matter, it is below
   1/100 of the change that zeroing wd, ad, add makes.
3. Reference: the MAM stresses of (a) equal a direct computation in this script: statics of the
   link on the same determinate support (pin at node 1, roller at node 21) under the full nodal
   load vector of each step (METHOD.md §3: rigid-body and deformation inertia of the lumped masses,
   pin forces), sections cut by hand, plus the damping term -sum s_i 2 zeta_i ad_i / omega_i.
   Beam elements are exact for nodal loads, so this equals the FE superposition to the round-off
   of the static solves (tolerance 1e-9 of each point's range, about cond(K) eps with a margin;
   measured 1e-12). MDM equals sum_i a_i s_i with the modal
   stresses s_i computed here from the mode shapes (Hermite cubic curvature, axial strain) to
   1e-9 of the largest range of the points, and those s_i equal the influence file's
   /modal_resultants to 1e-9 of their size (both measured near 1e-15).
4. Bad input (exit 1, the message, no output file and no temporary file left): a CSV missing a
   required column (rdd_y, C/fy); some but not all of ad_i (names ad_2) or wd (names wd_z); NaN in a
   CSV cell (line and column) and in the HDF5 a and force datasets (row and column = the step); a
   wrong fingerprint; an empty fingerprint with modal columns; a units line that is not SI;
   non-increasing time where rates must be derived (names the step); too few steps to derive.
Usage: external_trajectory_test.py BIN_DIR  (run from anywhere; prints the measured figures).
"""
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
WRITER = os.path.join(ROOT, "scripts", "write_external_trajectory.py")
MODEL = os.path.join(ROOT, "pipelines", "fourbar", "coupler.toml")
PY = sys.executable or "/usr/bin/python3"
BODY = "coupler"
N_MODES = 3
SAMPLES = 256
EPS = np.finfo(float).eps

# name, element id, xi, fibre (+1 top, -1 bottom)
POINTS = [("near_B", 1, 0.0, 1), ("quarter", 5, 1.0, -1), ("mid", 10, 1.0, 1), ("near_C", 20, 0.5, -1)]

failures = []


def check(condition, message):
    """Record a failed check (not `assert`: it must also fail under python -O)."""
    print(f"  {'ok' if condition else 'FAIL'}: {message}")
    if not condition:
        failures.append(message)
    return condition


def load_writer():
    spec = importlib.util.spec_from_file_location("write_external_trajectory", WRITER)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run(cmd, what):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"{what} failed (exit {r.returncode}): {' '.join(cmd)}\n{r.stdout}{r.stderr}")
    return r


def failed(r):
    """The error of a failed run, for the check's message."""
    return "" if r.returncode == 0 else f" (exit {r.returncode}: {r.stderr.strip()[-400:]})"


def write_points(path):
    with open(path, "w") as f:
        for name, element, xi, fibre in POINTS:
            f.write(f'[[points]]\nname = "{name}"\nbody = "{BODY}"\nelement = {element}\nxi = {xi}\n'
                    f'fibre = "{"top" if fibre > 0 else "bottom"}"\n\n')


class Recover:
    def __init__(self, bin_dir, work, influence, points):
        self.exe = os.path.join(bin_dir, "flexstress-recover")
        self.work, self.influence, self.points = work, influence, points

    def __call__(self, trajectory, out_name):
        out = os.path.join(self.work, out_name)
        r = subprocess.run([self.exe, "--trajectory", trajectory, "--influence", self.influence, "--points",
                            self.points, "-o", out, "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        stress = None
        if r.returncode == 0:
            with h5py.File(out, "r") as f:
                stress = {m: f[f"/{m}/stress_Pa"][()] for m in ("mam", "mdm")}
        return r, stress, out


def rel_diff(x, ref):
    """Worst |x - ref| over steps, per point, relative to the point's range of ref."""
    return np.max(np.abs(x - ref), axis=0) / np.ptp(ref, axis=0)


# --- the reference: statics of the pinned-roller link and modal stresses from the shapes ---------

def read_model(modes_path, influence_path):
    with h5py.File(modes_path, "r") as f:
        model = {"fingerprint": f.attrs["fingerprint"], "omega": f["omega_rad_s"][()], "ids": f["node_ids"][()],
                 "xyz": f["node_xyz_m"][()], "mass": f["node_mass_kg"][()], "shapes": f["shapes"][()],
                 "dofs": int(f.attrs["dofs_per_node"])}
        if isinstance(model["fingerprint"], bytes):
            model["fingerprint"] = model["fingerprint"].decode()
    with h5py.File(influence_path, "r") as f:
        model["section"] = f["section"][0]  # E, A, Iy, Iz, y_extreme, z_extreme
        model["element_ids"] = list(f["element_ids"][()])
        model["cases"] = f["cases"][()]
        model["case_resultants"] = f["case_resultants"][()]
        model["modal_resultants"] = f["modal_resultants"][()]
    return model


def point_stress_from_resultants(model, resultants):
    """(n_points x cols): the stress at each point of unit columns of resultants (file-formats §4.3)."""
    E, A, _, Iz, y_ext, _ = model["section"]
    out = np.zeros((len(POINTS), resultants.shape[1]))
    for k, (_, element, xi, fibre) in enumerate(POINTS):
        e = model["element_ids"].index(element)
        for end, weight in ((0, 1.0 - xi), (1, xi)):
            row = (e * 2 + end) * 6
            out[k] += weight * (resultants[row + 0] / A - resultants[row + 5] * fibre * y_ext / Iz)
    return out


def element_nodes(model, element):
    """Node indices of element `element` of the straight mesh line: ids element, element + 1."""
    ids = list(model["ids"])
    return ids.index(element), ids.index(element + 1)


def modal_stress_from_shapes(model):
    """(n_points x m): axial strain and Hermite-cubic curvature of each mode shape as a displacement."""
    E, A, _, Iz, y_ext, _ = model["section"]
    d, x = model["dofs"], model["xyz"][:, 0]
    out = np.zeros((len(POINTS), model["shapes"].shape[1]))
    for k, (_, element, xi, fibre) in enumerate(POINTS):
        a, b = element_nodes(model, element)
        length = x[b] - x[a]
        ua, va, ra = (model["shapes"][a * d + c] for c in range(3))
        ub, vb, rb = (model["shapes"][b * d + c] for c in range(3))
        curvature = ((-6 + 12 * xi) * va / length**2 + (-4 + 6 * xi) * ra / length + (6 - 12 * xi) * vb / length**2 +
                     (-2 + 6 * xi) * rb / length)
        out[k] = E * (ub - ua) / length - E * curvature * fibre * y_ext
    return out


def direct_mam(model, traj):
    """MAM by statics: every step's full nodal load on the pin (node 1) / roller (node 21) support."""
    E, A, _, Iz, y_ext, _ = model["section"]
    d, m = model["dofs"], traj["a"].shape[1]
    x, y, mass = model["xyz"][:, 0], model["xyz"][:, 1], model["mass"]
    phi_x = model["shapes"][0::d, :m]  # (n x m)
    phi_y = model["shapes"][1::d, :m]
    rdd_g = traj["rdd"] - traj["g"]
    w, wd = traj["w"][:, 2:3], traj["wd"][:, 2:3]  # (n_t x 1)
    # Rigid: -m (rdd - g + wd x s0 + w x (w x s0)); planar: wd x s0 = wd (-y, x), w x (w x s0) = -w^2 (x, y).
    fx = -mass * (rdd_g[:, 0:1] - wd * y - w**2 * x)
    fy = -mass * (rdd_g[:, 1:2] + wd * x - w**2 * y)
    # Deformation: -m [(add - w^2 a) phi + (wd a + 2 w ad) J phi], J phi = (-phi_y, phi_x).
    c_in = traj["add"] - w**2 * traj["a"]
    c_cross = wd * traj["a"] + 2 * w * traj["ad"]
    fx += -mass * (c_in @ phi_x.T - c_cross @ phi_y.T)
    fy += -mass * (c_in @ phi_y.T + c_cross @ phi_x.T)
    ids = list(model["ids"])
    for node, force in traj["attachments"]:
        fx[:, ids.index(node)] += force[:, 0]
        fy[:, ids.index(node)] += force[:, 1]
    pin, roller = ids.index(1), ids.index(21)
    x0, y0 = x[pin], y[pin]
    span = x[roller] - x0
    moment_about_pin = fy @ (x - x0) - fx @ (y - y0)
    r_roller_y = -moment_about_pin / span
    r_pin_x, r_pin_y = -fx.sum(axis=1), -fy.sum(axis=1) - r_roller_y
    out = np.zeros((traj["a"].shape[0], len(POINTS)))
    for k, (_, element, xi, fibre) in enumerate(POINTS):
        a, b = element_nodes(model, element)
        xc = x[a] + xi * (x[b] - x[a])
        left = np.arange(len(ids)) <= a  # the free body left of the cut (inside the element)
        n_axial = -(r_pin_x + fx[:, left].sum(axis=1))
        m_z = r_pin_y * (xc - x0) + fy[:, left] @ (xc - x[left]) + fx[:, left] @ (y[left] - 0.0)
        out[:, k] = n_axial / A - m_z * fibre * y_ext / Iz
    return out


def read_trajectory(path):
    with h5py.File(path, "r") as f:
        g = f[f"/bodies/{BODY}"]
        traj = {k: g[k][()] for k in ("rdd", "w", "wd", "g", "a", "ad", "add", "damping_ratio", "omega_rad_s")}
        traj["t_s"] = f["/time_s"][()]
        traj["attachments"] = [(int(g[f"attachments/{n}"].attrs["node_id"]), g[f"attachments/{n}/force_N"][()])
                               for n in g["attachments"]]
    return traj


# --- the error budget of the derived rates -------------------------------------------------------

def derivative_bound(order, amplitude, freq, h_max):
    """docs/file-formats.md §6.5 (common/smooth_derivative.h DerivativeErrorBound) for one sinusoid."""
    x = freq * h_max  # = 2 pi / N
    return (x**5 if order == 1 else 2 * x**4) * amplitude * freq**order


def rounding_bound(order, values, h_min):
    """Data rounding amplified by the one-sided end windows: 12 e / h and 30 e / h^2."""
    return (12 if order == 1 else 30) * EPS * np.max(np.abs(values)) / h_min**order


def derived_tolerance(model, traj, harmonics, derived):
    """Per point: bound on |MAM(derived) - MAM(given)| when the fields in `derived` come from
    differentiation ('wd' from w, 'ad' from a, 'add' from a or, with 'add_from_ad', from ad)."""
    t = traj["t_s"]
    steps = np.diff(t)
    h_max, h_min = steps.max(), steps.min()
    m = traj["a"].shape[1]
    # Error bounds of each derived signal over the run.
    d_wd = 0.0
    if "wd" in derived:
        d_wd = sum(derivative_bound(1, amp, f, h_max) for amp, f in harmonics["w"]) + rounding_bound(1, traj["w"], h_min)
    d_ad, d_add = np.zeros(m), np.zeros(m)
    for i in range(m):
        parts = harmonics[f"a_{i + 1}"]
        if "ad" in derived:
            d_ad[i] = sum(derivative_bound(1, amp, f, h_max) for amp, f in parts) + rounding_bound(1, traj["a"][:, i], h_min)
        if "add_from_ad" in derived:
            d_add[i] = (sum(derivative_bound(1, amp * f, f, h_max) for amp, f in parts) +
                        rounding_bound(1, traj["ad"][:, i], h_min))
        elif "add" in derived:
            d_add[i] = sum(derivative_bound(2, amp, f, h_max) for amp, f in parts) + rounding_bound(2, traj["a"][:, i], h_min)
    # Stresses per unit coefficient of the cases the derived fields enter (file-formats §4.1).
    S = point_stress_from_resultants(model, model["case_resultants"])
    s = point_stress_from_resultants(model, model["modal_resultants"])

    def case(kind, mode=-1, term=-1):
        for c, row in enumerate(model["cases"]):
            if int(row[0]) == kind and int(row[1]) == mode and int(row[2]) == term:
                return S[:, c]
        raise SystemExit(f"influence file: no case kind {kind} mode {mode} term {term}")

    w_max, a_max = np.max(np.abs(traj["w"][:, 2])), np.max(np.abs(traj["a"]), axis=0)
    bound = np.abs(case(0, term=5)) * d_wd  # rigid wd_z
    for i in range(m):
        bound += np.abs(case(2, mode=i)) * d_add[i]  # add_i - w^2 a_i
        bound += np.abs(case(3, mode=i)) * (a_max[i] * d_wd + 2 * w_max * d_ad[i])  # wd a_i + 2 w ad_i
        bound += np.abs(s[:, i]) * 2 * traj["damping_ratio"][i] / model["omega"][i] * d_ad[i]  # damping
    return bound


# --- the checks ----------------------------------------------------------------------------------

def main(bin_dir):
    fea = os.path.join(bin_dir, "flexstress-fea")
    for exe in (fea, os.path.join(bin_dir, "flexstress-recover")):
        if not os.access(exe, os.X_OK):
            sys.exit(f"{exe}: not found or not executable (build the project first)")
    writer = load_writer()
    work = tempfile.mkdtemp(prefix="flexstress-external-")
    try:
        modes, influence, points = (os.path.join(work, n) for n in ("modes.h5", "influence.h5", "points.toml"))
        run([fea, "modes", "--model", MODEL, "-o", modes, "--influence", influence, "-q"], "flexstress-fea modes")
        write_points(points)
        model = read_model(modes, influence)
        omega = model["omega"][:N_MODES]
        recover = Recover(bin_dir, work, influence, points)
        path = lambda name: os.path.join(work, name)  # noqa: E731

        def write(*args, samples=SAMPLES):
            run([PY, WRITER, "--fingerprint", model["fingerprint"], "--omega-rad-s", *(f"{w:.17g}" for w in omega),
                 "--body", BODY, "--samples-per-period", str(samples), *args], "write_external_trajectory.py")

        write("--h5", path("a.h5"), "--csv", path("b.csv"))
        write("--h5", path("d.h5"), "--csv", path("c.csv"), "--omit", "wd,ad,add", "--no-moments")
        write("--csv", path("e.csv"), "--omit", "add")
        traj = read_trajectory(path("a.h5"))
        steps = np.diff(traj["t_s"])
        print(f"trajectory: {traj['t_s'].size} steps, h from {steps.min():.3g} to {steps.max():.3g} s, "
              f"{2 * np.pi / writer.fastest_rad_s(omega) / steps.max():.0f} samples per period of the fastest "
              f"signal at the largest step")

        print("1. layouts")
        ra, sa, _ = recover(path("a.h5"), "a.stress.h5")
        rb, sb, _ = recover(path("b.csv"), "b.stress.h5")
        if not (check(ra.returncode == 0, "recover on the HDF5 trajectory: exit 0" + failed(ra)) and
                check(rb.returncode == 0, "recover on the CSV trajectory: exit 0" + failed(rb))):
            return
        for method in ("mam", "mdm"):
            worst = rel_diff(sb[method], sa[method]).max()
            check(worst <= 1e-12, f"{method}: CSV and HDF5 agree: {worst:.2e} <= 1e-12 of the range")
        for r, name in ((ra, "a.h5"), (rb, "b.csv")):
            check("absent: derived" not in r.stderr, f"{name}: no derivation warning")

        print("2. derived rates")
        rc, sc, _ = recover(path("c.csv"), "c.stress.h5")
        rd, sd, _ = recover(path("d.h5"), "d.stress.h5")
        re_, se, _ = recover(path("e.csv"), "e.stress.h5")
        if not all(check(r.returncode == 0, f"recover on {n}: exit 0" + failed(r))
                   for r, n in ((rc, "c.csv"), (rd, "d.h5"), (re_, "e.csv"))):
            return
        warn = "flexstress-recover: warning: "
        check(f"{warn}{path('c.csv')}: body '{BODY}': columns wd_x, wd_y, wd_z, ad_1..ad_3, add_1..add_3 absent: "
              "derived wd from w, ad from a, add from a (second derivative) by local least-squares quintic" in rc.stderr,
              "c.csv: the warning names the file, the columns, what was derived and how")
        check(f"{warn}{path('d.h5')}: body '{BODY}': datasets wd, ad, add absent: derived wd from w, ad from a, "
              "add from a (second derivative)" in rd.stderr, "d.h5: the warning names the file and the datasets")
        check(f"{warn}{path('e.csv')}: body '{BODY}': columns add_1..add_3 absent: derived add from ad by" in re_.stderr,
              "e.csv: add derived from the given ad")
        for r, name in ((rc, "c.csv"), (rd, "d.h5")):
            check(re.search(r"largest time step is \S+ s, \S+ samples per period", r.stderr) is not None,
                  f"{name}: the warning states the sampling and the expected error")
        for method in ("mam", "mdm"):
            worst = rel_diff(sd[method], sc[method]).max()
            check(worst <= 1e-12, f"{method}: derived from the CSV and from the HDF5 agree: {worst:.2e} <= 1e-12")
        check(np.array_equal(sc["mdm"], sa["mdm"]), "MDM does not change when the rates are derived")
        tol_c = derived_tolerance(model, traj, writer.harmonics(omega), {"wd", "ad", "add"})
        tol_e = derived_tolerance(model, traj, writer.harmonics(omega), {"add_from_ad"})
        rng = np.ptp(sa["mam"], axis=0)
        err_c = np.max(np.abs(sc["mam"] - sa["mam"]), axis=0)
        err_e = np.max(np.abs(se["mam"] - sa["mam"]), axis=0)
        for k, (name, *_) in enumerate(POINTS):
            check(err_c[k] <= tol_c[k] + 1e-12 * rng[k],
                  f"{name}: MAM with wd, ad, add derived: error {err_c[k] / rng[k]:.2e} <= bound "
                  f"{tol_c[k] / rng[k]:.2e} of the range")
            check(err_e[k] <= tol_e[k] + 1e-12 * rng[k],
                  f"{name}: MAM with add derived from ad: error {err_e[k] / rng[k]:.2e} <= bound "
                  f"{tol_e[k] / rng[k]:.2e} of the range")
        # The same trajectory with the derivable fields zeroed: how much they matter.
        shutil.copy(path("a.h5"), path("zero.h5"))
        with h5py.File(path("zero.h5"), "r+") as f:
            for name in ("wd", "ad", "add"):
                f[f"/bodies/{BODY}/{name}"][...] = 0.0
        rz, sz, _ = recover(path("zero.h5"), "zero.stress.h5")
        if check(rz.returncode == 0, "recover with wd, ad, add zeroed: exit 0" + failed(rz)):
            effect = np.max(np.abs(sz["mam"] - sa["mam"]), axis=0)
            for k, (name, *_) in enumerate(POINTS):
                check(100 * tol_c[k] < effect[k], f"{name}: the bound ({tol_c[k] / rng[k]:.2e}) is below 1/100 of what "
                      f"the rates contribute ({effect[k] / rng[k]:.2e} of the range)")

        print("3. direct computation")
        s_shapes = modal_stress_from_shapes(model)
        s_file = point_stress_from_resultants(model, model["modal_resultants"])
        worst = np.max(np.abs(s_shapes - s_file)) / np.max(np.abs(s_file))
        check(worst <= 1e-9, f"modal stresses from the shapes and from /modal_resultants agree: {worst:.2e} <= 1e-9")
        # Relative to the largest range of the points: at near_B (the pin) the modal stresses are
        # round-off of the others (a pin carries no moment), and so is MDM there.
        mdm = traj["a"] @ s_shapes[:, :N_MODES].T
        worst = np.max(np.abs(sa["mdm"] - mdm)) / np.max(np.ptp(mdm, axis=0))
        check(worst <= 1e-9, f"MDM = sum_i a_i s_i: {worst:.2e} <= 1e-9 of the largest range")
        damping = -(traj["ad"] * (2 * traj["damping_ratio"] / omega)) @ s_shapes[:, :N_MODES].T
        mam = direct_mam(model, traj) + damping
        worst = rel_diff(sa["mam"], mam)
        for k, (name, *_) in enumerate(POINTS):
            check(worst[k] <= 1e-9, f"{name}: MAM = statics of the full load + damping term: {worst[k]:.2e} <= 1e-9 "
                  f"of the range ({np.ptp(mam[:, k]) / 1e6:.3g} MPa)")

        print("4. bad input")
        bad_input(recover, write, path, model)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def csv_parts(path):
    """(header lines, column names, data rows as lists of strings)."""
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    return lines[:k], lines[k].split(","), [line.split(",") for line in lines[k + 1:]]


def write_csv(path, header, columns, rows):
    with open(path, "w") as f:
        f.write("\n".join(header + [",".join(columns)] + [",".join(r) for r in rows]) + "\n")


def drop_column(src, dst, name):
    header, columns, rows = csv_parts(src)
    k = columns.index(name)
    write_csv(dst, header, columns[:k] + columns[k + 1:], [r[:k] + r[k + 1:] for r in rows])


def bad_input(recover, write, path, model):
    write("--h5", path("small.h5"), "--csv", path("small.csv"), samples=12)
    write("--csv", path("small_derive.csv"), "--omit", "wd,ad,add", samples=12)
    header, columns, rows = csv_parts(path("small.csv"))
    cases = []  # (file, expected message parts)

    for column in ("rdd_y", "C/fy"):
        name = f"bad_missing_{column.replace('/', '_')}.csv"
        drop_column(path("small.csv"), path(name), column)
        cases.append((name, [f"{path(name)}: missing column '{column}'"]))
    drop_column(path("small.csv"), path("bad_partial_ad.csv"), "ad_2")
    cases.append(("bad_partial_ad.csv", [f"{path('bad_partial_ad.csv')}: missing column 'ad_2' (column 'ad_1' is "
                                         "present: give all of ad_1..ad_3, or none of them to have ad derived from a)"]))
    drop_column(path("small.csv"), path("bad_partial_wd.csv"), "wd_z")
    cases.append(("bad_partial_wd.csv", ["missing column 'wd_z' (column 'wd_x' is present"]))

    nan_rows = [list(r) for r in rows]
    nan_rows[17][columns.index("a_2")] = "nan"
    write_csv(path("bad_nan.csv"), header, columns, nan_rows)
    line = len(header) + 1 + 17 + 1
    cases.append(("bad_nan.csv", [f"{path('bad_nan.csv')}:{line}: column 'a_2': value nan is not finite"]))

    for dataset, row, col in ((f"/bodies/{BODY}/a", 17, 1), (f"/bodies/{BODY}/attachments/C/force_N", 5, 0)):
        name = f"bad_nan_{dataset.split('/')[-1]}.h5"
        shutil.copy(path("small.h5"), path(name))
        with h5py.File(path(name), "r+") as f:
            data = f[dataset][()]
            data[row, col] = np.nan
            f[dataset][...] = data
        cases.append((name, [f"{path(name)}: {dataset}: non-finite value at row {row}, column {col}"]))

    def with_header(name, key, value):
        new = [f"# {key}: {value}" if h.startswith(f"# {key}:") else h for h in header]
        write_csv(path(name), new, columns, rows)

    with_header("bad_fingerprint.csv", "fingerprint", "0123456789abcdef")
    cases.append(("bad_fingerprint.csv", [f"fingerprint mismatch for body '{BODY}'"]))
    with_header("bad_empty_fingerprint.csv", "fingerprint", "")
    cases.append(("bad_empty_fingerprint.csv", ["header 'fingerprint' is empty, but the body has 3 modal columns",
                                                "h5dump -a /fingerprint modes.h5"]))
    with_header("bad_units.csv", "units", "mm, ms, N")
    cases.append(("bad_units.csv", ["header 'units: mm, ms, N': the layout is SI only"]))

    d_header, d_columns, d_rows = csv_parts(path("small_derive.csv"))
    swapped = [list(r) for r in d_rows]
    swapped[30][0], swapped[31][0] = swapped[31][0], swapped[30][0]
    write_csv(path("bad_time.csv"), d_header, d_columns, swapped)
    cases.append(("bad_time.csv", ["they cannot be derived", "time_s must increase strictly, but step 31"]))
    write_csv(path("bad_short.csv"), d_header, d_columns, d_rows[:2])
    cases.append(("bad_short.csv", ["needs at least 3 time steps"]))

    for name, expected in cases:
        r, _, out = recover(path(name), "bad.stress.h5")
        leftovers = [f for f in os.listdir(os.path.dirname(out)) if ".partial-" in f or f == os.path.basename(out)]
        message = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
        check(r.returncode == 1 and all(e in r.stderr for e in expected) and not leftovers,
              f"{name}: exit {r.returncode} (1), no output left ({leftovers}), message: {message}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(os.path.abspath(sys.argv[1]))
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")
