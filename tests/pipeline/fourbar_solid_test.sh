#!/usr/bin/env bash
# The four-bar with its coupler meshed as a solid (make -f Makefile.pipeline fourbar-solid) end to
# end: Gmsh mesh, fea modes and influence of the solid, sim with the joints at its interface nodes,
# recover at its points. Reference: the same four-bar with the 20-element beam coupler. The midspan
# sxx of the upper face over the last crank cycle must agree within 0.2 % of the range for MAM and
# MDM (measured 0.070 % and 0.085 %: the solid's own 3D effects), and the von Mises stress next to
# pin B must be positive and below the midspan's.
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
