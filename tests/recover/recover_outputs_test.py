"""flexstress-recover's outputs end to end on the beam example (ctest: recover.outputs).

Runs the real tools (fea modes, fea influence, sim, recover) on pipelines/beam with the damped
harmonic scene, then checks recover's outputs against independent computations in this script:
- hot spots (--hotspots 3): each one's peak and time equal its own history's, they are ranked, at
  distinct nodes, and not below any user point (the brute-force scan of every fibre is
  tests/recover/full_field_test.cpp);
- fatigue (--fatigue): damage per point and method equals this script's own ASTM E1049 rainflow
  count (written from the standard's text, anchored by its Fig. 6 example in fatigue_test.cpp)
  with the same Basquin curve and Palmgren-Miner sum (1e-9 relative);
- the hot spots are at distinct nodes (two elements meeting at a node give one hot spot);
- the MAM - MDM data and the equilibrium residual per step agree with the histories and the
  summary attributes;
- all outputs or none (a failing --csv leaves no stress file), and a dead run's .partial file is
  removed by the next run;
- bad input (a field output without a solid body, an unknown criterion, nothing to recover, a
  bad fatigue table, an empty time range, -o naming a directory): non-zero exit, a message naming the problem, no output file.
Usage: /usr/bin/python3 tests/recover/recover_outputs_test.py BUILD/bin
"""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BEAM = os.path.join(ROOT, "pipelines", "beam")
failures = []


def check(ok, message):
    print(("ok   " if ok else "FAIL ") + message)
    if not ok:
        failures.append(message)


def run(cmd, expect_ok=True):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if expect_ok and r.returncode != 0:
        sys.exit(f"command failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    return r


def reversals(x):
    """Turning points of x (plateaus merged, ends kept)."""
    out = [x[0]]
    for v in x[1:]:
        if v == out[-1]:
            continue
        if len(out) >= 2 and (out[-1] - out[-2]) * (v - out[-1]) > 0:
            out[-1] = v  # still rising or falling
        else:
            out.append(v)
    return out


def rainflow(x):
    """ASTM E1049-85 5.4.4, written from the standard's text: (range, mean, count) cycles."""
    stack, cycles = [], []
    for v in reversals(list(x)):
        stack.append(v)
        while len(stack) >= 3:
            X = abs(stack[-1] - stack[-2])
            Y = abs(stack[-2] - stack[-3])
            if X < Y:
                break
            if len(stack) == 3:  # Y contains the starting point: half cycle, drop the start
                cycles.append((Y, 0.5 * (stack[0] + stack[1]), 0.5))
                stack.pop(0)
            else:
                cycles.append((Y, 0.5 * (stack[-2] + stack[-3]), 1.0))
                del stack[-3:-1]
    for a, b in zip(stack[:-1], stack[1:]):
        cycles.append((abs(b - a), 0.5 * (a + b), 0.5))
    return cycles


def damage(cycles, ds_ref, n_ref, k):
    return sum(c * (r / ds_ref) ** k / n_ref for r, _, c in cycles if r > 0)


def main():
    bin_dir = os.path.abspath(sys.argv[1])
    fea, sim, recover = (os.path.join(bin_dir, t) for t in ("flexstress-fea", "flexstress-sim", "flexstress-recover"))
    with tempfile.TemporaryDirectory() as work:
        p = lambda name: os.path.join(work, name)
        model = os.path.join(BEAM, "beam.toml")
        run([fea, "modes", "--model", model, "-o", p("modes.h5"), "-q"])
        run([fea, "influence", "--model", model, "--modes", p("modes.h5"), "-o", p("influence.h5"), "-q"])
        run([sim, "--scene", os.path.join(BEAM, "scenes", "harm1p5_damped.toml"), "--modes", f"beam={p('modes.h5')}",
             "-o", p("trajectory.h5"), "-q"])
        with open(p("fatigue.toml"), "w") as f:
            f.write("[fatigue]\nsn_reference_range_Pa = 90e6\nsn_reference_cycles = 2e6\nsn_slope = 3\n")
        base = [recover, "--trajectory", p("trajectory.h5"), "--influence", p("influence.h5")]
        run(base + ["--points", os.path.join(BEAM, "points.toml"), "--hotspots", "3", "--fatigue", p("fatigue.toml"),
                    "-o", p("stress.h5"), "-q"])
        with h5py.File(p("stress.h5"), "r") as s:
            names = [n.decode() if isinstance(n, bytes) else n for n in s["points"][()]]
            methods = [n.decode() if isinstance(n, bytes) else n for n in s["methods"][()]]
            stress = {m: s[m]["stress_Pa"][()] for m in methods}
            t = s["time_s"][()]
            hot = s["hotspots"]["point_index"][()]
            peak = s["hotspots"]["peak_Pa"][()]
            peak_t = s["hotspots"]["time_s"][()]
            check(s["hotspots"].attrs["criterion"] in ("vonmises", b"vonmises"), "hot spots scanned by von Mises")
            check(len(hot) == 3 and names[hot[0]] == "hot_beam_1", f"three hot spots, the first named hot_beam_1 ({names})")
            mam = stress["mam"]
            for r, k in enumerate(hot):
                i = int(np.argmax(np.abs(mam[:, k])))
                check(abs(abs(mam[i, k]) - peak[r]) <= 1e-9 * peak[0] and abs(t[i] - peak_t[r]) < 1e-12,
                      f"hot spot {r + 1}: peak {peak[r]:.6g} Pa at {peak_t[r]:.6g} s is its own history's")
            check(all(peak[r] >= peak[r + 1] for r in range(len(peak) - 1)), "hot spots ranked by peak")
            user = [k for k in range(len(names)) if k not in hot]
            check(peak[0] >= np.abs(mam[:, user]).max() * (1 - 1e-12),
                  "the first hot spot is at least the largest user point (midspan)")
            locations = [n.decode() if isinstance(n, bytes) else n for n in s["point_locations"][()]]
            nodes = [loc.split("(node ")[1].split(")")[0] for loc in (locations[k] for k in hot)]
            check(len(set(nodes)) == len(nodes), f"the hot spots are at distinct nodes ({nodes})")
            for m in methods:
                d = s["fatigue"][m]["damage"][()]
                for k in range(len(names)):
                    ref = damage(rainflow(stress[m][:, k]), 90e6, 2e6, 3)
                    check(abs(d[k] - ref) <= 1e-9 * max(ref, 1e-300),
                          f"fatigue {m} {names[k]}: damage {d[k]:.6e} = independent rainflow {ref:.6e}")
            diff = np.abs(stress["mam"] - stress["mdm"]).max(axis=0)
            check(np.allclose(s["mam_mdm"]["max_abs_difference_Pa"][()], diff, rtol=0, atol=1e-9 * np.abs(mam).max()),
                  "MAM - MDM per point equals the histories' difference")
            res = s["equilibrium"]["residual"][()]
            check(res.shape == (len(t), 1), "one equilibrium residual per step")
            summary = float(s.attrs["summary.equilibrium_residual.beam"])
            check(abs(res.max() - summary) <= 1e-3 * max(summary, 1e-300) + 1e-300,
                  f"the residual's maximum {res.max():.4g} is the summary's {summary:.4g}")
            # The beam's supports are its real ground supports: the residual is their reaction
            # ratio, which for a clamped beam under a central load is of order one (not an error).
            check(0.05 < res.max() < 1.5, f"support reaction ratio {res.max():.3g} of order one")

        # Hot spots alone (no points file) make a stress file of the hot spots only.
        run(base + ["--hotspots", "2", "-o", p("hot_only.h5"), "-q"])
        with h5py.File(p("hot_only.h5"), "r") as s:
            check(len(s["points"]) == 2, "--hotspots without --points gives the hot spots")

        def refused(args, needle, label):
            out = p("bad.h5")
            r = run(base + args + ["-o", out], expect_ok=False)
            check(r.returncode != 0 and needle in r.stderr and not os.path.exists(out),
                  f"{label}: refused naming '{needle}' ({r.stderr.strip().splitlines()[-1] if r.stderr else ''})")

        pts = ["--points", os.path.join(BEAM, "points.toml")]
        refused(pts + ["--field", p("f.xdmf")], "solid", "field output on a frame body")
        refused(pts + ["--field", p("f.vtk")], ".xdmf", "field output not .xdmf")
        refused(pts + ["--hotspots", "2", "--criterion", "vonmisses"], "vonmisses", "unknown criterion")
        refused([], "--points", "nothing to recover")
        with open(p("bad_fatigue.toml"), "w") as f:
            f.write("[fatigue]\nsn_reference_range_Pa = 90e6\nsn_reference_cycles = 2e6\nsn_slope = -3\n")
        refused(pts + ["--fatigue", p("bad_fatigue.toml")], "sn_slope", "negative S-N slope")
        with open(p("typo_fatigue.toml"), "w") as f:
            f.write("[fatigue]\nsn_reference_range_Pa = 90e6\nsn_reference_cycles = 2e6\nsn_slope = 3\nrepeat = 2\n")
        refused(pts + ["--fatigue", p("typo_fatigue.toml")], "repeat", "misspelt fatigue key")
        # All outputs or none: a CSV that cannot be written leaves no stress file either.
        with open(p("plain_file"), "w") as f:
            f.write("x")
        r = run(base + pts + ["-o", p("tx.h5"), "--csv", os.path.join(p("plain_file"), "s.csv")], expect_ok=False)
        left = [n for n in os.listdir(work) if n.startswith("tx.h5")]
        check(r.returncode != 0 and not left, f"a failing --csv leaves no stress file ({left}; {r.stderr.strip()})")
        # -o naming a directory is refused and the directory survives.
        os.mkdir(p("outdir"))
        r = run(base + pts + ["-o", p("outdir")], expect_ok=False)
        check(r.returncode != 0 and "is a directory" in r.stderr and os.path.isdir(p("outdir")),
              f"-o naming a directory refused ({r.stderr.strip()})")
        # A killed run's temporary file (its process gone) is removed by the next run.
        dead = subprocess.Popen(["true"])
        dead.wait()
        stale = p(f"stress.h5.partial-{dead.pid}")
        with open(stale, "w") as f:
            f.write("half")
        run(base + pts + ["-o", p("stress.h5"), "-q"])
        check(not os.path.exists(stale), "a dead run's .partial file is cleaned up")
        # A fibre offset of 1e300 m gives non-finite stresses: refused before anything is written.
        with open(p("far_points.toml"), "w") as f:
            f.write('[[points]]\nname = "far"\nbody = "beam"\nelement = 10\nxi = 1.0\ny_m = 1e300\nz_m = 0.0\n')
        r = run(base + ["--points", p("far_points.toml"), "-o", p("far.h5"), "-q"], expect_ok=False)
        check(r.returncode != 0 and "point 'far'" in r.stderr and "at step" in r.stderr and not os.path.exists(p("far.h5")),
              f"a non-finite stress is refused naming the point ({r.stderr.strip()})")
        # sim: -o and --csv naming one file, and a --csv that fails, leave no trajectory.
        step_scene = os.path.join(BEAM, "scenes", "step.toml")
        r = run([sim, "--scene", step_scene, "--modes", f"beam={p('modes.h5')}", "-o", p("same.h5"),
                 "--csv", f"beam={p('same.h5')}", "-q"], expect_ok=False)
        check(r.returncode != 0 and "also the trajectory file" in r.stderr and not os.path.exists(p("same.h5")),
              f"sim -o equal to --csv refused ({r.stderr.strip()})")
        r = run([sim, "--scene", step_scene, "--modes", f"beam={p('modes.h5')}", "-o", p("half.h5"),
                 "--csv", "beam=" + os.path.join(p("plain_file"), "t.csv"), "-q"], expect_ok=False)
        check(r.returncode != 0 and not [n for n in os.listdir(work) if n.startswith("half.h5")],
              f"sim: a failing --csv leaves no trajectory ({r.stderr.strip()})")
        # An empty time range: a CSV trajectory with its header lines and no rows.
        run([sim, "--scene", os.path.join(BEAM, "scenes", "step.toml"), "--modes", f"beam={p('modes.h5')}",
             "-o", p("step.h5"), "--csv", f"beam={p('step.csv')}", "-q"])
        with open(p("step.csv")) as f, open(p("empty.csv"), "w") as g:
            lines = f.readlines()
            header = next(k for k, line in enumerate(lines) if not line.startswith("#"))
            g.writelines(lines[:header + 1])  # comment lines and the column names, no rows
        out = p("bad.h5")
        r = run([recover, "--trajectory", p("empty.csv"), "--influence", p("influence.h5")] + pts + ["-o", out],
                expect_ok=False)
        check(r.returncode != 0 and "no data rows" in r.stderr and not os.path.exists(out),
              f"empty time range refused ({r.stderr.strip()})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
