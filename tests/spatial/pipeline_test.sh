#!/usr/bin/env bash
# The spatial showcase (make -f Makefile.pipeline spatial, docs/spatial.md) at reduced size end to
# end: a coarser coupler mesh, 3 crank cycles at 120 outputs each, a 10 + 8 mode reference. Checks:
# - the motion is spatial: all 12 rigid-body terms and all 9 entries of every used mode's B_i
#   (METHOD.md §3) reach a non-zero fraction of their group's largest value over the run, and the
#   coupler's influence file has the general case table (12 + 9 per mode + 6 per load node);
# - the methods against the same-mesh many-mode reference over the last cycle: MAM within 1e-2 of
#   the range at every point (full size: 1.1e-3), MDM at least 10 times worse, QSR worse
#   than MAM;
# - against the geometrically exact follower (a spatial nodal beam of the same 12 elements): MAM
#   within 5e-2 of the range (full size: 1.5e-2, the linear model's error at 1.7 % of the Euler
#   load), MDM and QSR worse;
# - the equilibrium residual (METHOD.md §4) of both bodies stays below 5e-3 at every step;
# - the field output of the last cycle (XDMF + HDF5): one frame per output step, and the field at
#   the first hot spot's node equals that point's history (single precision, 1e-6);
# - the table and both plots exist; a points edit reruns recover only, a scene edit sim and recover.
set -euo pipefail
build=$1
src=$(cd "$(dirname "$0")/../.." && pwd)
runs=$(mktemp -d /tmp/flexstress-spatial-XXXXXX)
trap 'rm -rf "$runs"' EXIT
start=$(date +%s)
make -s -C "$src" -f Makefile.pipeline --no-print-directory BUILD="$build" RUNS="$runs" QUIET=-q \
  SPATIAL_H=0.006 SPATIAL_CYCLES=3 SPATIAL_OUTPUTS=120 SPATIAL_MODES_REF_COUPLER=10 SPATIAL_MODES_REF_FOLLOWER=8 \
  spatial > "$runs/make.log" 2>&1 || { cat "$runs/make.log"; exit 1; }
echo "make spatial (reduced): $(( $(date +%s) - start )) s"
cat "$runs/spatial/summary.txt"
# Reruns (make -n -W: as if the file had changed, without touching it): a points edit reruns
# recover only, a scene edit sim and recover, never fea.
vars=(BUILD="$build" RUNS="$runs" SPATIAL_H=0.006 SPATIAL_CYCLES=3 SPATIAL_OUTPUTS=120 SPATIAL_MODES_REF_COUPLER=10 SPATIAL_MODES_REF_FOLLOWER=8)
for what in points scene; do
  plan=$(make -n -C "$src" -f Makefile.pipeline --no-print-directory "${vars[@]}" -W pipelines/spatial/$what.toml spatial)
  n_fea=$(grep -c 'flexstress-fea' <<< "$plan" || true)
  n_sim=$(grep -c 'flexstress-sim' <<< "$plan" || true)
  n_rec=$(grep -c 'flexstress-recover' <<< "$plan" || true)
  echo "after a $what edit make would run: fea $n_fea, sim $n_sim, recover $n_rec"
  expect_sim=0; [ $what = scene ] && expect_sim=4
  if [ "$n_fea" -ne 0 ] || [ "$n_sim" -ne $expect_sim ] || [ "$n_rec" -lt 3 ]; then echo "FAIL: reruns after a $what edit"; exit 1; fi
done
/usr/bin/python3 - "$runs/spatial" <<'PY'
import re, sys, xml.etree.ElementTree as ET
import h5py, numpy as np
d = sys.argv[1]
fail = 0
def bad(msg):
    global fail
    print("FAIL: " + msg); fail = 1
def skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
# 1. spatial motion and the general case table
with h5py.File(d + "/main/trajectory.h5", "r") as f:
    if f.attrs["summary.formulation"] != "spatial": bad("formulation %s" % f.attrs["summary.formulation"])
    g = f["bodies/coupler"]
    rdd, gv, w, wd = g["rdd"][()], g["g"][()], g["w"][()], g["wd"][()]
    a, ad, add = g["a"][()], g["ad"][()], g["add"][()]
c = np.column_stack([rdd - gv, wd, w ** 2, w[:, 0] * w[:, 1], w[:, 1] * w[:, 2], w[:, 2] * w[:, 0]])
peak = np.abs(c).max(0)
for lo, hi in ((0, 3), (3, 6), (6, 12)):
    ratio = peak[lo:hi] / peak[lo:hi].max()
    print("rigid terms %d-%d, max |c_j| / largest of the group: %s" % (lo, hi - 1, " ".join("%.2e" % r for r in ratio)))
    if not (ratio > 1e-3).all(): bad("a rigid-body term of group %d-%d is (nearly) zero: %s" % (lo, hi - 1, ratio))
Bmax = np.zeros((a.shape[1], 3, 3))
for t in range(len(w)):
    W, Wd = skew(w[t]), skew(wd[t])
    for i in range(a.shape[1]):
        Bmax[i] = np.maximum(Bmax[i], np.abs((W @ W + Wd) * a[t, i] + 2 * W * ad[t, i] + add[t, i] * np.eye(3)))
for i in range(a.shape[1]):
    r = Bmax[i] / Bmax[i].max()
    print("mode %d: smallest max |(B_i)_jk| / largest %.2e" % (i + 1, r.min()))
    if not r.min() > 1e-6: bad("mode %d: a deformation-inertia coefficient is zero: %s" % (i + 1, r))
with h5py.File(d + "/main/coupler_influence.h5", "r") as f:
    kinds = f["cases"][()][:, 0].astype(int)
    n_modes = len(f["omega_rad_s"][()])
counts = [int((kinds == k).sum()) for k in range(8)]
if counts != [12, 9 * n_modes, 0, 0, 0, 6, 6, 0]: bad("coupler case table %s (%d modes)" % (counts, n_modes))
# 2. the methods against the many-mode reference (summary table)
text = open(d + "/summary.txt").read()
worst = re.search(r"\| worst \| \| (\S+) \| (\S+) \| (\S+) \|", text)
mam, mdm, qsr = (float(x) for x in worst.groups())
print("worst error against the reference: MAM %.2e, MDM %.2e, QSR %.2e" % (mam, mdm, qsr))
if not mam < 1e-2: bad("MAM error %.3g" % mam)
if not mdm > 10 * mam: bad("MDM error %.3g not 10 times MAM's %.3g" % (mdm, mam))
if not qsr > mam: bad("QSR error %.3g not above MAM's %.3g" % (qsr, mam))
worst = re.findall(r"\| worst \| \| (\S+) \| (\S+) \| (\S+) \|", text)
if len(worst) != 2: bad("expected 2 reference tables, found %d" % len(worst))
mam, mdm, qsr = (float(x) for x in worst[1])
print("worst error against the nodal follower: MAM %.2e, MDM %.2e, QSR %.2e" % (mam, mdm, qsr))
if not mam < 5e-2: bad("MAM error against the nodal follower %.3g" % mam)
if not (mdm > mam and qsr > mam): bad("MDM %.3g or QSR %.3g not above MAM's %.3g against the nodal follower" % (mdm, qsr, mam))
# 3. equilibrium residual at every step
with h5py.File(d + "/stress.h5", "r") as f:
    res = f["equilibrium/residual"][()]
    bodies = [b.decode() for b in f["equilibrium/bodies"][()]]
    n_t = len(f["time_s"][()])
for k, b in enumerate(bodies):
    print("equilibrium residual %s: max %.2e over %d steps" % (b, res[:, k].max(), len(res)))
    if not (len(res) == n_t and res[:, k].max() < 5e-3): bad("equilibrium residual of %s: %.3g" % (b, res[:, k].max()))
# 4. the field of the last cycle
root = ET.parse(d + "/field.xdmf").getroot()
frames = root.find("Domain").find("Grid").findall("Grid")
with h5py.File(d + "/field.h5", "r") as f, h5py.File(d + "/field_stress.h5", "r") as s:
    if len(frames) != 121 or len(f["time_s"][()]) != 121: bad("%d field frames, expected 121" % len(frames))
    names = [n.decode() for n in s["points"][()]]
    loc = [n.decode() for n in s["point_locations"][()]][names.index("hot_coupler_1")]
    node = int(loc.split()[1])
    col = list(f["coupler/node_ids"][()]).index(node)
    field = f["coupler/vonmises_Pa"][()][:, col]
    hist = s["mam"]["stress_Pa"][()][:, names.index("hot_coupler_1")]
    err = np.abs(field - hist).max() / np.abs(hist).max()
    print("field: %d frames; at hot spot node %d it equals the history to %.2g" % (len(frames), node, err))
    if not err < 1e-6: bad("field at node %d differs from the history by %.3g" % (node, err))
import os
for png in ("stress.png", "spatial.png"):
    if os.path.getsize(os.path.join(d, png)) < 10000: bad(png + " is missing or empty")
sys.exit(fail)
PY
