#!/usr/bin/python3
"""An external simulator for the rigid four-bar: closed-form kinematics and Newton-Euler joint
forces, written as the coupler's trajectory in flexstress's external CSV layout
(docs/file-formats.md). It shares no code with flexstress-sim; flexstress-recover turns its output
into QSR stresses, which must equal those of the simulator's rigid-link run.

The links' masses are those of the body models' lumped nodes (half of each element's rho A L at
each end node, plus the point masses), as flexstress-fea lumps them; the crank is driven at
constant speed, so its inertia does not enter the coupler's joint forces.

Usage: fourbar_rigid_reference.py SCENE COUPLER_MODEL FOLLOWER_MODEL OUTPUT.csv
"""
import math
import os
import sys
import tomllib

import numpy as np


def load(path):
    with open(path, "rb") as f:
        return tomllib.load(f)


def lumped_link(model):
    """Mass, centre-of-mass distance from node 1, inertia about the centre, length, last node id."""
    line = model["mesh"]["line"]
    length = float(np.linalg.norm(np.subtract(line["to_m"], line["from_m"])))
    n_el = line["elements"]
    x = np.linspace(0.0, length, n_el + 1)
    m = np.zeros(n_el + 1)
    half = 0.5 * model["material"]["rho_kg_m3"] * model["section"]["A_m2"] * length / n_el
    m[:-1] += half
    m[1:] += half
    for p in model.get("point_masses", []):
        m[p["node"] - 1] += p["mass_kg"]
    mass = m.sum()
    xc = (m * x).sum() / mass
    return mass, xc, (m * (x - xc) ** 2).sum(), length, n_el + 1


def rot(v, th):
    c, s = math.cos(th), math.sin(th)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def perp(v):
    return np.array([-v[1], v[0]])


def kinematics(r2, r3, r4, r1, th2, w2):
    """Open assembly (C left of B->D). Returns angles, rates and accelerations of the 3 links."""
    B = r2 * np.array([math.cos(th2), math.sin(th2)])
    D = np.array([r1, 0.0])
    bd = D - B
    dist = np.linalg.norm(bd)
    phi = math.acos((r3 ** 2 + dist ** 2 - r4 ** 2) / (2 * r3 * dist))
    th3 = math.atan2(bd[1], bd[0]) + phi
    C = B + r3 * np.array([math.cos(th3), math.sin(th3)])
    th4 = math.atan2(C[1] - D[1], C[0] - D[0])
    e3, e4 = np.array([math.cos(th3), math.sin(th3)]), np.array([math.cos(th4), math.sin(th4)])
    # Loop B + r3 e3 = D + r4 e4, differentiated: r3 w3 perp(e3) - r4 w4 perp(e4) = -vB.
    vB = r2 * w2 * perp(np.array([math.cos(th2), math.sin(th2)]))
    M = np.column_stack([r3 * perp(e3), -r4 * perp(e4)])
    w3, w4 = np.linalg.solve(M, -vB)
    aB = -r2 * w2 ** 2 * np.array([math.cos(th2), math.sin(th2)])  # constant crank speed
    rhs = -aB + r3 * w3 ** 2 * e3 - r4 * w4 ** 2 * e4
    a3, a4 = np.linalg.solve(M, rhs)
    return B, C, D, (th3, w3, a3), (th4, w4, a4), aB


def main():
    scene_path, coupler_path, follower_path, out = sys.argv[1:5]
    scene = load(scene_path)
    drv = scene["drivers"][0]
    w2 = drv["speed_rpm"] * 2 * math.pi / 60
    th0 = math.radians(drv.get("initial_deg", 0.0))
    period = 2 * math.pi / w2
    n_out = int(round(scene["time"]["t_end_cycles"] * scene["time"]["outputs_per_cycle"])) + 1
    dt = period / scene["time"]["outputs_per_cycle"]
    g = np.array(scene["scene"]["gravity_m_s2"][:2], dtype=float)
    ground = [j for j in scene["joints"] if j["name"] == "D"][0]["point1_m"][0]
    crank = [b for b in scene["bodies"] if b["name"] == "crank"][0]["points"][1]["xyz_m"][0]
    m3, c3, I3, r3, last3 = lumped_link(load(coupler_path))
    m4, c4, I4, r4, _ = lumped_link(load(follower_path))
    rows = []
    for k in range(n_out):
        t = k * dt
        B, C, D, (th3, w3, a3), (th4, w4, a4), aB = kinematics(crank, r3, r4, ground, th0 + w2 * t, w2)
        e3, e4 = np.array([math.cos(th3), math.sin(th3)]), np.array([math.cos(th4), math.sin(th4)])
        # Centre-of-mass accelerations (points on each link's axis).
        aG3 = aB + c3 * (a3 * perp(e3) - w3 ** 2 * e3)
        aG4 = c4 * (a4 * perp(e4) - w4 ** 2 * e4)
        G3, G4 = B + c3 * e3, D + c4 * e4
        # Unknowns FB, FC (pin forces on the coupler at B and C), FD (on the follower at D);
        # the follower gets -FC at C. Newton's law for both links, Euler's about each centre.
        A = np.zeros((6, 6))
        rhs = np.zeros(6)
        cross = lambda r: np.array([-r[1], r[0]])  # (r x F)_z = cross(r) . F
        A[0:2, 0:2] = np.eye(2)
        A[0:2, 2:4] = np.eye(2)
        rhs[0:2] = m3 * (aG3 - g)
        A[2, 0:2] = cross(B - G3)
        A[2, 2:4] = cross(C - G3)
        rhs[2] = I3 * a3
        A[3:5, 2:4] = -np.eye(2)
        A[3:5, 4:6] = np.eye(2)
        rhs[3:5] = m4 * (aG4 - g)
        A[5, 2:4] = -cross(C - G4)
        A[5, 4:6] = cross(D - G4)
        rhs[5] = I4 * a4
        FB, FC = np.split(np.linalg.solve(A, rhs)[:4], 2)
        # Coupler body frame: origin B, x from B to C.
        to_body = lambda v: rot(v, -th3)
        rdd, gb = to_body(aB), to_body(g)
        fB, fC = to_body(FB), to_body(FC)
        rows.append([t, rdd[0], rdd[1], 0, 0, 0, w3, 0, 0, a3, gb[0], gb[1], 0,
                     fB[0], fB[1], 0, 0, 0, 0, fC[0], fC[1], 0, 0, 0, 0])
    header = ["# flexstress-trajectory-csv: 1", "# body: coupler", "# fingerprint: ", "# motion: planar",
              "# units: SI (m, s, rad, N, N m); all vectors in the body frame", "# damping_ratio:", "# omega_rad_s:",
              "# attachment: B node=1", f"# attachment: C node={last3}",
              "t_s,rdd_x,rdd_y,rdd_z,w_x,w_y,w_z,wd_x,wd_y,wd_z,g_x,g_y,g_z,"
              "B/fx,B/fy,B/fz,B/mx,B/my,B/mz,C/fx,C/fy,C/fz,C/mx,C/my,C/mz"]
    tmp = out + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(x)) for x in r) + "\n")
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
