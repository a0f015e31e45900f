#!/usr/bin/env bash
# Benchmark of nodal-beam links (issues 4 and 11) on the paper's four-bar: coupler and follower as
# co-rotational beams of 4, 8, 16, 32 and 64 elements, 6 crank cycles at 340 rpm, output every crank
# degree, the scene's tolerances (rtol 1e-8). Baseline, measured in the same run: the same scene
# with modal links (2 modes each, the paper's model). Prints the sim wall time and IDA steps with
# the default sparse linear algebra (KLU) and, up to DENSE_MAX elements, with the dense LU
# (linear_solver = "dense", the only one before issue 11), each with its ratio to the baseline,
# and the change of the midspan stresses over the steady (6th) cycle between successive
# refinements, in percent of the stress range. Up to SPATIAL_MAX elements it also runs the same
# scene in the spatial formulation (spatial co-rotational beams, 6 dofs per node, dense LU).
# Usage: [ELEMENTS="4 8 16 32 64"] [DENSE_MAX=32] [SPATIAL_MAX=16] bench/fourbar_nodal.sh [build-dir]
set -euo pipefail
BUILD=${1:-build}
SIM=$BUILD/bin/flexstress-sim
PY=${PY:-/usr/bin/python3}
ELEMENTS=${ELEMENTS:-4 8 16 32 64}
DENSE_MAX=${DENSE_MAX:-32}
SPATIAL_MAX=${SPATIAL_MAX:-16}
DIR=$(mktemp -d /tmp/flexstress-bench.XXXXXX)
trap 'rm -rf "$DIR"' EXIT
make -s -f Makefile.pipeline BUILD="$BUILD" runs/fourbar/coupler/modes.h5 runs/fourbar/follower/modes.h5 QUIET=-q > /dev/null
SCENE=pipelines/fourbar/scene.toml
MODES="--modes coupler=runs/fourbar/coupler/modes.h5 --modes follower=runs/fourbar/follower/modes.h5"

echo "flexstress-sim nodal-beam four-bar benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}"
echo "scene $SCENE: 6 crank cycles at 340 rpm, 2161 outputs, rtol 1e-8, atol 1e-10"
seconds() { sed -E 's/.* ([0-9.e+-]+) s; max constraint.*/\1/' <<< "$1"; }
steps() { sed -E 's/.*: ([0-9]+) steps.*/\1/' <<< "$1"; }
line=$("$SIM" --scene "$SCENE" $MODES -o "$DIR/modal.h5" 2>&1 | grep 'integrated to')
base=$(seconds "$line")
printf '%-22s %10s %8s %8s %12s %8s %8s %12s %8s %8s\n' "links" "sim [s]" "steps" "ratio" "dense LU [s]" "steps" "ratio" \
  "spatial [s]" "steps" "ratio"
printf '%-22s %10.3f %8d %8.2f\n' "modal, 2 modes" "$base" "$(steps "$line")" 1
ratio() { awk -v a="$1" -v b="$base" 'BEGIN { printf "%.2f", a / b }'; }
# The nodal runs are the pipeline's own rules (Makefile.pipeline: the link models and the scene
# by --set), each in a directory of its own; QUIET= lets the sim's timing line through. The dense
# run is the same sim command (make -n -B prints it) with linear_solver = "dense".
# variant N MAX NAME SETTINGS: "seconds steps ratio" of the N-element sim command with SETTINGS
# added (up to MAX elements; three empty fields beyond).
variant() {
  local n=$1 max=$2 name=$3 settings=$4 traj="$DIR/n$1/fourbar/nodal$1/trajectory.h5" cmd vline
  if [ "$n" -gt "$max" ]; then echo '"" "" ""'; return; fi
  cmd=$(make -n -B -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$DIR/n$n" QUIET= FOURBAR_NODAL_ELEMENTS="$n" "$traj" |
        grep 'flexstress-sim ' | sed "s|-o $traj|$settings -o $DIR/$name$n.h5|")
  vline=$(eval "$cmd" 2>&1 | grep 'integrated to')
  echo "$(seconds "$vline") $(steps "$vline") $(ratio "$(seconds "$vline")")"
}
for n in $ELEMENTS; do
  line=$(make -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$DIR/n$n" QUIET= FOURBAR_NODAL_ELEMENTS="$n" \
         "$DIR/n$n/fourbar/stress_nodal.h5" 2>&1 | grep 'integrated to')
  s=$(seconds "$line")
  eval "dense=($(variant "$n" "$DENSE_MAX" dense "--set time.linear_solver=dense"))"
  eval "spatial=($(variant "$n" "$SPATIAL_MAX" spatial "--set scene.formulation=spatial"))"
  printf '%-22s %10.3f %8d %8.2f %12s %8s %8s %12s %8s %8s\n' "nodal, $n elements" "$s" "$(steps "$line")" "$(ratio "$s")" \
    "${dense[@]}" "${spatial[@]}"
done
"$PY" - "$DIR" $ELEMENTS <<'EOF'
import csv, sys
d = sys.argv[1]
elements = [int(x) for x in sys.argv[2:]]
def steady(n):
    with open(f"{d}/n{n}/fourbar/stress_nodal.csv") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    return {h.split("/")[0]: [r[i] for r in data[-361:]] for i, h in enumerate(head) if i > 0}
prev = None
print("midspan stress over the steady cycle (MPa) and change from the previous refinement (% of range)")
for n in elements:
    s = steady(n)
    cols = []
    for p in ("coupler_mid", "follower_mid"):
        lo, hi = min(s[p]) / 1e6, max(s[p]) / 1e6
        change = "" if prev is None else " change %6.2f %%" % (100 * max(abs(a - b) for a, b in zip(s[p], prev[p])) / (max(s[p]) - min(s[p])))
        cols.append(f"{p} {lo:7.2f} .. {hi:6.2f}{change}")
    print(f"{n:3d} elements: " + "; ".join(cols))
    prev = s
# Against the two references of the four-bar study, when `make -f Makefile.pipeline fourbar` has
# made them: the linear-elastic limit (8 modes) and the 32-element nodal answer.
try:
    with open("runs/fourbar/stress.csv") as f:
        rows = list(csv.reader(f))
except OSError:
    sys.exit(0)
head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
limit = {h.split("/")[0]: [r[i] for r in data[-361:]] for i, h in enumerate(head) if h.endswith("/limit/sxx")}
top = steady(32) if 32 in elements else None
print("max |s_N - reference| over the steady cycle, in % of the reference's range")
for n in elements if top else []:
    s = steady(n)
    cols = []
    for p in ("coupler_mid", "follower_mid"):
        e = [100 * max(abs(a - b) for a, b in zip(s[p], r)) / (max(r) - min(r)) for r in (limit[p], top[p])]
        cols.append(f"{p} vs limit {e[0]:6.2f} %, vs nodal(32) {e[1]:6.3f} %")
    print(f"{n:3d} elements: " + "; ".join(cols))
EOF
