#!/usr/bin/env bash
# Benchmark of undamped nodal beams (issue 11): the paper's four-bar with coupler and follower as
# co-rotational beams of N elements (16), two crank cycles at 340 rpm, the midspan stresses over
# the second cycle. Baseline, measured in the same run: the same scene damped at 2 % under IDA
# (the damped cycle). Reference: IDA at damping_ratio 1e-5, the light-damping limit (1e-4 is
# within 0.8 % of it, docs/nodal-beams.md §2). Rows: IDA at 1e-4; the undamped beams under the
# generalised-alpha integrator at three steps and two rho_inf; with UNDAMPED_IDA=1 also IDA
# undamped (about 70 s). Prints wall time, steps, the ratio to the baseline and the largest
# stress difference from the reference in % of its range.
# Usage: [N=16] [UNDAMPED_IDA=0] bench/nodal_undamped.sh [build-dir]
set -euo pipefail
BUILD=${1:-build}
N=${N:-16}
PY=${PY:-/usr/bin/python3}
DIR=$(mktemp -d /tmp/flexstress-bench.XXXXXX)
trap 'rm -rf "$DIR"' EXIT
traj="$DIR/fourbar/nodal$N/trajectory.h5"
# The pipeline's own sim command for N elements (Makefile.pipeline), with two cycles.
make -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$DIR" QUIET=-q FOURBAR_NODAL_ELEMENTS="$N" \
  "$DIR/fourbar/nodal$N/coupler.toml" "$DIR/fourbar/nodal$N/follower.toml" > /dev/null
sim_cmd=$(make -n -B -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$DIR" QUIET= FOURBAR_NODAL_ELEMENTS="$N" "$traj" |
          grep 'flexstress-sim ' | sed "s|-o $traj||")
mid=$((N / 2))
echo "flexstress-sim undamped nodal-beam benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}"
echo "scene pipelines/fourbar/scene.toml, nodal links of $N elements, 2 crank cycles at 340 rpm, rtol 1e-8;"
echo "stresses at the midspans (element $mid) over the second cycle"
run() {  # NAME SETTINGS...: runs sim and recover; prints "seconds steps"
  local name=$1 line
  shift
  line=$(eval "$sim_cmd --set time.t_end_cycles=2 $* -o $DIR/$name.h5" 2>&1 | grep 'integrated to')
  "$BUILD/bin/flexstress-recover" --trajectory "$DIR/$name.h5" --points pipelines/fourbar/points.toml \
    --set points.coupler_mid.element=$mid --set points.follower_mid.element=$mid -o "$DIR/${name}_stress.h5" \
    --csv "$DIR/$name.csv" -q 2> /dev/null
  echo "$(sed -E 's/.* ([0-9.e+-]+) s; max constraint.*/\1/' <<< "$line") $(sed -E 's/.*: ([0-9]+) steps.*/\1/' <<< "$line")"
}
zeta() { echo "--set bodies.coupler.damping_ratio=$1 --set bodies.follower.damping_ratio=$1"; }
alpha() { echo "$(zeta 0) --set time.integrator=generalized_alpha --set time.step_s=$1 --set time.rho_inf=$2"; }
rows=("ida_2pc|IDA, damping 2 % (baseline)|$(zeta 0.02)"
      "ida_1e-5|IDA, damping 1e-5 (reference)|$(zeta 1e-5)"
      "ida_1e-4|IDA, damping 1e-4|$(zeta 1e-4)"
      "ga_245|gen.-alpha undamped, h 2.45e-4 s, rho 0.8|$(alpha 2.45e-4 0.8)"
      "ga_098|gen.-alpha undamped, h 9.8e-5 s, rho 0.8|$(alpha 9.8e-5 0.8)"
      "ga_049|gen.-alpha undamped, h 4.9e-5 s, rho 0.8|$(alpha 4.9e-5 0.8)"
      "ga_245_r05|gen.-alpha undamped, h 2.45e-4 s, rho 0.5|$(alpha 2.45e-4 0.5)")
[ "${UNDAMPED_IDA:-0}" = 1 ] && rows+=("ida_0|IDA, undamped|$(zeta 0)")
: > "$DIR/table"
for r in "${rows[@]}"; do
  IFS='|' read -r name label settings <<< "$r"
  read -r s steps < <(run "$name" "$settings")
  echo "$name|$label|$s|$steps" >> "$DIR/table"
done
"$PY" - "$DIR" <<'EOF'
import csv, sys
d = sys.argv[1]
def cycle(name):
    with open(f"{d}/{name}.csv") as f:
        rows = list(csv.reader(f))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    return {h.split("/")[0]: [r[i] for r in data[-361:]] for i, h in enumerate(head) if i > 0}
table = [line.rstrip("\n").split("|") for line in open(f"{d}/table")]
ref = cycle("ida_1e-5")
base = float(table[0][2])
print("%-42s %8s %9s %7s %22s %22s" % ("run", "sim [s]", "steps", "ratio", "coupler vs reference", "follower vs reference"))
for name, label, seconds, steps in table:
    stress = cycle(name)
    cols = []
    for p in ("coupler_mid", "follower_mid"):
        r = ref[p]
        rng = max(r) - min(r)
        cols.append("%6.2f %% (range %5.1f)" % (100 * max(abs(a - b) for a, b in zip(stress[p], r)) / rng,
                                               (max(stress[p]) - min(stress[p])) / 1e6))
    print("%-42s %8.3f %9d %7.2f %22s %22s" % (label, float(seconds), int(steps), float(seconds) / base, *cols))
EOF
