#!/usr/bin/python3
"""Writes an external trajectory, computed in closed form (not by flexstress-sim), in both layouts
that flexstress-recover reads: the CSV of docs/file-formats.md §6 and the HDF5 trajectory file of
§3 (schema flexstress.trajectory, version 2). For tests of the file contract and of the rate
derivation (§6.5), and as a worked example for the authors of other simulators.

The scene: one planar link (pipelines/fourbar/coupler.toml: pinned-pinned body frame, origin at
node 1, x axis through node 21) whose frame origin runs on a circle of radius R at the crank rate
Omega while the frame rocks,
    r(t)     = R (cos Omega t, sin Omega t)                       (inertial, m)
    theta(t) = theta0 + beta sin(Omega t) + gamma sin(2 Omega t + psi)
so, in the body frame (A(theta) the rotation body -> inertial):
    w_z  = beta Omega cos(Omega t) + 2 gamma Omega cos(2 Omega t + psi)
    wd_z = -beta Omega^2 sin(Omega t) - 4 gamma Omega^2 sin(2 Omega t + psi)
    rdd  = A^T r'' = -R Omega^2 A^T (cos Omega t, sin Omega t),   g = A^T (0, -9.81)
with modal coordinates, for i = 1..m (omega_i the modes file's frequencies),
    a_i = A_i [sin((i + 2) Omega t + i/2) + 0.3 sin(0.6 omega_i t + i)],   A_i = 2e-4 / i^2 sqrt(kg) m
(a forced part at a crank harmonic and a vibration below the mode's frequency) and their
analytic rates, and pin forces on the body at node 1 ('B') and node 21 ('C'), body frame:
    B: ( F0 cos Omega t,  F1 sin Omega t + F2 cos 3 Omega t)
    C: (-F0 cos Omega t + F3 sin 2 Omega t, -F1 sin Omega t + F2 sin 4 Omega t)
The forces are prescribed, not solved from the motion: the loads are not self-equilibrated and
recover reports a large equilibrium residual. That does not matter for the stresses at a
determinate support (METHOD.md §4), which is what the tests compare.

Time grid: N samples per period of the fastest signal (fastest_rad_s) over one crank period,
t_k = h (k + j sin 1.7 k) with jitter j (0: uniform; j < 0.5 keeps it increasing). harmonics()
lists the (amplitude, frequency) content of each derivable signal, for error budgets.

Usage (the fingerprint and the frequencies must be those of the modes file, e.g.
`h5dump -a /fingerprint modes.h5`, `h5dump -d /omega_rad_s -m %.17g modes.h5`):
    write_external_trajectory.py --fingerprint HEX --omega-rad-s W1 W2 W3 \\
        [--body coupler] [--damping-ratio 0.02] [--samples-per-period 256] [--jitter 0.25] \\
        [--omit ad,add,wd] [--no-moments] [--csv out.csv] [--h5 out.h5]
--omit leaves those fields out of both files (recover then derives them, with a warning).
Needs numpy and h5py only (Debian: python3-numpy, python3-h5py).
"""
import argparse
import math
import os
import sys

import numpy as np

# Scene constants (SI).
OMEGA = 340.0 * 2.0 * math.pi / 60.0   # crank rate, rad/s (the four-bar's 340 rpm)
RADIUS_M = 0.0762                       # origin circle (the paper's crank length, 3 in)
THETA0, BETA, GAMMA, PSI = 0.3, 0.4, 0.15, 0.7
GRAVITY = 9.81
FORCES_N = (10.0, 15.0, 3.0, 2.0)       # F0..F3
MODAL_AMPLITUDE = 2.0e-4                # A_i = MODAL_AMPLITUDE / i^2, sqrt(kg) m
ATTACHMENTS = (("B", 1), ("C", 21))     # name, body-model node id
FIELDS = ("wd", "ad", "add")            # what --omit may leave out


def harmonics(omega):
    """{'w': [(amplitude, rad/s), ...], 'a_1': [...], ...}: the sinusoids each signal is made of
    (constants left out), for the error budget of derived rates."""
    h = {"w": [(BETA * OMEGA, OMEGA), (2 * GAMMA * OMEGA, 2 * OMEGA)]}
    for i, w_i in enumerate(omega):
        amp = MODAL_AMPLITUDE / (i + 1) ** 2
        h[f"a_{i + 1}"] = [(amp, (i + 3) * OMEGA), (0.3 * amp, 0.6 * w_i)]
    return h


def fastest_rad_s(omega):
    """Highest frequency in the trajectory (the forces reach 4 Omega)."""
    return max([4 * OMEGA] + [f for parts in harmonics(omega).values() for _, f in parts])


def time_grid(omega, samples_per_period, jitter):
    """Times over one crank period, `samples_per_period` per period of the fastest signal."""
    h = 2.0 * math.pi / fastest_rad_s(omega) / samples_per_period
    n = int(math.ceil(2.0 * math.pi / OMEGA / h)) + 1
    k = np.arange(n, dtype=float)
    return h * (k + jitter * np.sin(1.7 * k))


def scene(t, omega):
    """The trajectory at times t (n_t): a dict of (n_t x 3) and (n_t x m) arrays, body frame, SI."""
    n, n_modes = t.size, len(omega)
    om = OMEGA
    theta = THETA0 + BETA * np.sin(om * t) + GAMMA * np.sin(2 * om * t + PSI)
    w_z = BETA * om * np.cos(om * t) + 2 * GAMMA * om * np.cos(2 * om * t + PSI)
    wd_z = -BETA * om**2 * np.sin(om * t) - 4 * GAMMA * om**2 * np.sin(2 * om * t + PSI)
    c, s = np.cos(theta), np.sin(theta)

    def to_body(vx, vy):  # A^T v, A = [[c, -s], [s, c]]
        out = np.zeros((n, 3))
        out[:, 0] = c * vx + s * vy
        out[:, 1] = -s * vx + c * vy
        return out

    zeros = np.zeros((n, 3))
    d = {"t_s": t}
    d["rdd"] = to_body(-RADIUS_M * om**2 * np.cos(om * t), -RADIUS_M * om**2 * np.sin(om * t))
    d["w"] = zeros.copy()
    d["w"][:, 2] = w_z
    d["wd"] = zeros.copy()
    d["wd"][:, 2] = wd_z
    d["g"] = to_body(np.zeros(n), -GRAVITY * np.ones(n))
    d["a"], d["ad"], d["add"] = (np.zeros((n, n_modes)) for _ in range(3))
    for i in range(n_modes):
        for k, (amp, freq) in enumerate(harmonics(omega)[f"a_{i + 1}"]):
            phase = (i + 1) * (0.5 if k == 0 else 1.0)
            d["a"][:, i] += amp * np.sin(freq * t + phase)
            d["ad"][:, i] += amp * freq * np.cos(freq * t + phase)
            d["add"][:, i] += -amp * freq**2 * np.sin(freq * t + phase)
    f0, f1, f2, f3 = FORCES_N
    force_b, force_c = zeros.copy(), zeros.copy()
    force_b[:, 0] = f0 * np.cos(om * t)
    force_b[:, 1] = f1 * np.sin(om * t) + f2 * np.cos(3 * om * t)
    force_c[:, 0] = -f0 * np.cos(om * t) + f3 * np.sin(2 * om * t)
    force_c[:, 1] = -f1 * np.sin(om * t) + f2 * np.sin(4 * om * t)
    d["attachments"] = [(ATTACHMENTS[0][0], ATTACHMENTS[0][1], force_b, zeros.copy()),
                        (ATTACHMENTS[1][0], ATTACHMENTS[1][1], force_c, zeros.copy())]
    return d


def write_csv(path, d, body, fingerprint, omega, damping, omit=(), moments=True):
    """docs/file-formats.md §6: header lines, then one row per time step, %.17g (lossless)."""
    m = d["a"].shape[1]
    cols, data = ["t_s"], [d["t_s"][:, None]]
    for name in ("rdd", "w", "wd", "g"):
        if name in omit:
            continue
        cols += [f"{name}_{c}" for c in "xyz"]
        data.append(d[name])
    for name in ("a", "ad", "add"):
        if name in omit:
            continue
        cols += [f"{name}_{i + 1}" for i in range(m)]
        data.append(d[name])
    for att, _, force, moment in d["attachments"]:
        cols += [f"{att}/f{c}" for c in "xyz"]
        data.append(force)
        if moments:
            cols += [f"{att}/m{c}" for c in "xyz"]
            data.append(moment)
    table = np.hstack(data)
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("# flexstress-trajectory-csv: 1\n")
        f.write(f"# body: {body}\n# fingerprint: {fingerprint}\n# motion: planar\n")
        f.write("# units: SI (m, s, rad, N, N m); modal coordinates in sqrt(kg) m; all vectors in the body frame\n")
        f.write("# source: scripts/write_external_trajectory.py (closed-form rocking link)\n")
        f.write("# damping_ratio:" + "".join(f" {z:.17g}" for z in damping) + "\n")
        f.write("# omega_rad_s:" + "".join(f" {w:.17g}" for w in omega) + "\n")
        for att, node, _, _ in d["attachments"]:
            f.write(f"# attachment: {att} node={node}\n")
        f.write(",".join(cols) + "\n")
        for row in table:
            f.write(",".join(f"{v:.17g}" for v in row) + "\n")
    os.replace(tmp, path)


def write_h5(path, d, body, fingerprint, omega, damping, omit=()):
    """docs/file-formats.md §3, as common/trajectory_file.cpp reads it."""
    import h5py  # only this writer needs it

    tmp = path + ".partial"
    with h5py.File(tmp, "w") as f:
        f.attrs["schema"] = "flexstress.trajectory"
        f.attrs["schema_version"] = np.int64(2)
        f.attrs["created_by"] = "scripts/write_external_trajectory.py"
        f.attrs["options"] = "scene = closed-form rocking link\nomit = " + ",".join(omit) + "\n"
        f.attrs["motion"] = "planar"

        def dataset(where, values, unit):
            ds = f.create_dataset(where, data=np.ascontiguousarray(values, dtype="<f8"))
            ds.attrs["unit"] = unit

        dataset("/time_s", d["t_s"], "s")
        g = f.create_group(f"/bodies/{body}")
        g.attrs["kind"] = "flexible" if d["a"].shape[1] > 0 else "rigid"
        g.attrs["fingerprint"] = fingerprint
        g.attrs["stiffened"] = np.int64(0)
        units = {"rdd": "m/s^2", "w": "rad/s", "wd": "rad/s^2", "g": "m/s^2", "a": "sqrt(kg) m",
                 "ad": "sqrt(kg) m/s", "add": "sqrt(kg) m/s^2"}
        for name, unit in units.items():
            if name not in omit:
                dataset(f"{g.name}/{name}", d[name], unit)
        dataset(f"{g.name}/damping_ratio", np.asarray(damping, dtype=float), "1")
        dataset(f"{g.name}/omega_rad_s", np.asarray(omega, dtype=float), "rad/s")
        atts = g.create_group("attachments")
        for att, node, force, moment in d["attachments"]:
            ag = atts.create_group(att)
            ag.attrs["node_id"] = np.int64(node)
            dataset(f"{ag.name}/force_N", force, "N")
            dataset(f"{ag.name}/moment_Nm", moment, "N m")
    os.replace(tmp, path)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fingerprint", required=True, help="fingerprint of the modes file (root attribute)")
    p.add_argument("--omega-rad-s", type=float, nargs="+", required=True,
                   help="circular frequencies of modes 1..m of the modes file; m = their count")
    p.add_argument("--body", default="coupler")
    p.add_argument("--damping-ratio", type=float, default=0.02, help="modal damping ratio of every mode")
    p.add_argument("--samples-per-period", type=float, default=256.0,
                   help="time steps per period of the fastest signal (default 256)")
    p.add_argument("--jitter", type=float, default=0.25, help="non-uniform steps: t_k = h (k + j sin 1.7k), j < 0.5")
    p.add_argument("--omit", default="", help="comma-separated fields to leave out: wd, ad, add")
    p.add_argument("--no-moments", action="store_true", help="CSV: leave out the (zero) moment columns")
    p.add_argument("--csv", help="output CSV path")
    p.add_argument("--h5", help="output HDF5 path")
    args = p.parse_args(argv)
    omit = tuple(x for x in args.omit.split(",") if x)
    bad = [x for x in omit if x not in FIELDS]
    if bad:
        p.error(f"--omit: unknown field '{bad[0]}' (expected {', '.join(FIELDS)})")
    if not 0 <= args.jitter < 0.5:
        p.error("--jitter must be in [0, 0.5)")
    if not args.samples_per_period >= 10:
        p.error("--samples-per-period must be >= 10")
    if not (args.csv or args.h5):
        p.error("nothing to write: give --csv and/or --h5")
    m = len(args.omega_rad_s)
    t = time_grid(args.omega_rad_s, args.samples_per_period, args.jitter)
    d = scene(t, args.omega_rad_s)
    damping = [args.damping_ratio] * m
    if args.csv:
        write_csv(args.csv, d, args.body, args.fingerprint, args.omega_rad_s, damping, omit, not args.no_moments)
    if args.h5:
        write_h5(args.h5, d, args.body, args.fingerprint, args.omega_rad_s, damping, omit)
    print(f"write_external_trajectory: {t.size} steps, {m} modes, omitted: {', '.join(omit) or 'none'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
