#!/usr/bin/env bash
# Benchmark of flexstress-recover (issue "complete recover"): time and peak memory of
#  (1) a long beam trajectory (10^6 steps; the beam example's damped harmonic scene over 5000
#      cycles), points only and with a hot-spot scan, chunked (default) against one block
#      (--chunk-steps n_t: the whole run's coefficients at once, what recover did before chunks);
#  (2) the solid four-bar coupler (800 hex20, 5237 nodes, 2161 steps): points, hot-spot scan of
#      every node, field output every step.
# Prints the BLAS kernel it ran with. Usage: bench/recover_stream.sh [build-dir]
set -euo pipefail
BUILD=${1:-build}
B=$BUILD/bin
DIR=$(mktemp -d /tmp/flexstress-bench.XXXXXX)
trap 'rm -rf "$DIR"' EXIT
M=pipelines/beam
echo "flexstress-recover benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}"
"$B/flexstress-fea" modes --model $M/beam.toml -o "$DIR/modes.h5" -q
"$B/flexstress-fea" influence --model $M/beam.toml --modes "$DIR/modes.h5" -o "$DIR/inf.h5" -q
"$B/flexstress-sim" --scene $M/scenes/harm1p5_damped.toml --modes beam="$DIR/modes.h5" --set time.t_end_cycles=5000 \
  --set time.rtol=1e-8 --set time.atol=1e-12 -o "$DIR/long.h5" -q
"$B/flexstress-recover" --trajectory "$DIR/long.h5" --influence "$DIR/inf.h5" --points $M/points.toml -o "$DIR/s.h5" 2>&1 \
  | grep "products through" | sed 's/^flexstress-recover: /BLAS: /'
N_T=$(h5dump -H -d /time_s "$DIR/long.h5" | sed -nE 's/.*SIMPLE \{ \( ([0-9]+) \).*/\1/p')
run() {  # label args... -> "seconds KiB"
  local label=$1; shift
  /usr/bin/time -f "%e %M" -o "$DIR/time" "$B/flexstress-recover" "$@" -q
  read -r s kib < "$DIR/time"
  printf '%-58s %7.2f s %8.0f MiB\n' "$label" "$s" "$(awk -v k="$kib" 'BEGIN { print k / 1024 }')"
  echo "$s $kib" > "$DIR/last"
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
BEAM="--trajectory $DIR/long.h5 --influence $DIR/inf.h5 --points $M/points.toml -o $DIR/s.h5"
echo "(1) beam, $N_T steps, 2 points (+ 5 hot spots of 21 nodes x 2 fibres)"
run "points, chunked" $BEAM;                              read -r t1 m1 < "$DIR/last"
run "points, one block (baseline)" $BEAM --chunk-steps "$N_T"; read -r t0 m0 < "$DIR/last"
echo "    chunked / one block: time $(ratio "$t1" "$t0"), memory $(ratio "$m1" "$m0")"
run "points + hot spots, chunked" $BEAM --hotspots 5;     read -r t1 m1 < "$DIR/last"
run "points + hot spots, one block (baseline)" $BEAM --hotspots 5 --chunk-steps "$N_T"; read -r t0 m0 < "$DIR/last"
echo "    chunked / one block: time $(ratio "$t1" "$t0"), memory $(ratio "$m1" "$m0")"

make -s -f Makefile.pipeline BUILD="$BUILD" runs/fourbar/solid/trajectory.h5 runs/fourbar/solid/influence.h5 QUIET=-q > /dev/null
S=runs/fourbar/solid
SOLID="--trajectory $S/trajectory.h5 --influence $S/influence.h5 --points pipelines/fourbar/solid/points.toml -o $DIR/solid.h5"
echo "(2) solid coupler, 5237 nodes, 2161 steps"
run "points (baseline)" $SOLID;                                 read -r t0 m0 < "$DIR/last"
run "points + hot-spot scan of every node" $SOLID --hotspots 5; read -r t1 m1 < "$DIR/last"
echo "    scan / points: time $(ratio "$t1" "$t0")"
run "points + scan + field output every step" $SOLID --hotspots 5 --field "$DIR/f.xdmf" --field-every 1
echo "    field data: $(du -m "$DIR/f.h5" | cut -f1) MiB"
