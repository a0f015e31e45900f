#!/usr/bin/env bash
# The four-bar with its coupler meshed as a solid (make -f Makefile.pipeline fourbar-solid) end to
# end: Gmsh mesh, fea modes and influence of the solid, sim with the joints at its interface nodes,
# recover at its points. Reference: the same four-bar with the 20-element beam coupler. The midspan
# sxx of the upper face over the last crank cycle must agree within 0.2 % of the range for MAM and
# MDM (measured 0.070 % and 0.085 %: the solid's own 3D effects), and the von Mises stress next to
# pin B must be positive and below the midspan's. The field output (XDMF + HDF5) must be
# consistent (every data path and shape the XDMF names exists in the HDF5 file, times and element
# counts agree) and hold the hot spot's own history at its node (single precision, 1e-6).
set -euo pipefail
build=$1
runs=$(mktemp -d /tmp/flexstress-runs-XXXXXX)
trap 'rm -rf "$runs"' EXIT
make -s -f Makefile.pipeline --no-print-directory BUILD="$build" RUNS="$runs" QUIET=-q "$runs/fourbar/solid/summary.txt" \
  > "$runs/make.log" 2>&1 || { cat "$runs/make.log"; exit 1; }
summary=$runs/fourbar/solid/summary.txt
cat "$summary"
/usr/bin/python3 - "$summary" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
fail = 0
for method in ("MAM", "MDM"):
    m = re.search(method + r":.*largest difference ([0-9.]+) % of the range", text)
    if not m or float(m.group(1)) > 0.2:
        print("FAIL: %s solid vs beam: %s" % (method, m.group(1) + " %" if m else "no line")); fail = 1
mid = float(re.search(r"coupler_mid_vonmises: von Mises \(MAM\) peak ([0-9.]+) MPa", text).group(1))
pin = float(re.search(r"coupler_near_B: von Mises \(MAM\) peak ([0-9.]+) MPa", text).group(1))
if not (0 < pin < mid):
    print("FAIL: von Mises next to pin B %.3f MPa, midspan %.3f MPa" % (pin, mid)); fail = 1
sys.exit(fail)
PY
/usr/bin/python3 - "$runs/fourbar/solid" <<'PY'
import sys, xml.etree.ElementTree as ET
import h5py, numpy as np
d = sys.argv[1]
fail = 0
def bad(msg):
    global fail
    print("FAIL: " + msg); fail = 1
root = ET.parse(d + "/field.xdmf").getroot()
frames = root.find("Domain").find("Grid").findall("Grid")
with h5py.File(d + "/field.h5", "r") as f, h5py.File(d + "/stress.h5", "r") as s:
    t = f["time_s"][()]
    if len(frames) != len(t): bad("%d XDMF frames, %d times" % (len(frames), len(t)))
    for k, fr in enumerate(frames):
        if abs(float(fr.find("Time").get("Value")) - t[k]) > 1e-9 * max(1.0, abs(t[k])): bad("frame %d time" % k)
        g = fr.find("Grid")
        topo, geo, attr = g.find("Topology"), g.find("Geometry"), g.find("Attribute")
        for item in (topo.find("DataItem"), geo.find("DataItem")):
            file, path = item.text.strip().split(":")
            dims = tuple(int(x) for x in item.get("Dimensions").split())
            if file != "field.h5" or f[path].size != int(np.prod(dims)): bad("frame %d: %s" % (k, item.text))
        start = attr.find("DataItem").findall("DataItem")[0].text.split()
        if int(start[0]) != k or int(start[1]) != 0: bad("frame %d: hyperslab starts at %s" % (k, start[:2]))
    topo = f["coupler/topology"][()]
    n_el, i = 0, 0
    sizes = {6: 4, 38: 10, 9: 8, 48: 20}
    while i < len(topo):
        i += 1 + sizes[int(topo[i])]; n_el += 1
    if n_el != int(frames[0].find("Grid").find("Topology").get("NumberOfElements")): bad("element count %d" % n_el)
    names = [n.decode() for n in s["points"][()]]
    locations = [n.decode() for n in s["point_locations"][()]]
    k = names.index("hot_coupler_1")
    node = int(locations[k].split()[1])
    col = list(f["coupler/node_ids"][()]).index(node)
    field = f["coupler/max_principal_Pa"][()]
    history = s["mam"]["stress_Pa"][()][:, k]
    steps = [int(np.argmin(np.abs(s["time_s"][()] - tk))) for tk in t]
    err = np.abs(field[:, col] - history[steps]).max() / np.abs(history).max()
    if err > 1e-6: bad("field at the hot spot's node differs from its history by %.3g of its peak" % err)
    if field.max() > s["hotspots"]["peak_Pa"][0] * (1 + 1e-6): bad("field exceeds the first hot spot's peak")
    print("field: %d frames, %d elements, hot spot node %d agrees to %.2g" % (len(t), n_el, node, err))
sys.exit(fail)
PY
