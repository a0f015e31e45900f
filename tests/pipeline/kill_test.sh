#!/usr/bin/env bash
# Crash safety (issue 17): SIGKILL each stage of the beam pipeline at random moments, then rerun
# make; the final outputs must be bit-identical to an uninterrupted run, and no partial file may
# ever be taken as finished (a later make must not skip a stage because a half output exists).
# Usage: tests/pipeline/kill_test.sh BUILD [KILLS_PER_STAGE] [SEED]   (from the repository root)
set -euo pipefail
BUILD=$(cd "$1" && pwd)
KILLS=${2:-20}
SEED=${3:-17}
RANDOM=$SEED
BIN=$BUILD/bin
WORK=$(mktemp -d /tmp/flexstress-kill.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
TARGET=beam/harm1p5_damped/stress.h5
mk() { make -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$1" QUIET=-q "$1/$TARGET" > "$WORK/make.log" 2>&1; }

# The reference: one uninterrupted run.
mk "$WORK/ref"
outputs() {  # run dir -> the data of every final output, as text (HDF5 provenance holds timings)
  local d=$1/beam
  cat "$d/harm1p5_damped/stress.csv"
  h5dump -d /omega_rad_s -d /shapes "$d/modes.h5" | tail -n +2
  h5dump -d /case_resultants -d /modal_resultants "$d/influence.h5" | tail -n +2
  h5dump -d /bodies/beam/a -d /bodies/beam/add "$d/harm1p5_damped/trajectory.h5" | tail -n +2
  h5dump -d /mam/stress_Pa -d /mdm/stress_Pa "$d/harm1p5_damped/stress.h5" | tail -n +2
}
outputs "$WORK/ref" > "$WORK/ref.txt"

failures=0
for stage in "flexstress-fea modes" "flexstress-fea influence" "flexstress-sim" "flexstress-recover"; do
  hits=0
  for k in $(seq "$KILLS"); do
    runs=$WORK/run
    rm -rf "$runs"
    # Everything upstream of the stage first, uninterrupted.
    case $stage in
      "flexstress-fea influence") mk "$runs" ; rm -f "$runs/beam/influence.h5" "$runs/beam/harm1p5_damped/stress.h5" ;;
      # (the trajectory is a secondary file of a pattern chain: make rebuilds it only for a missing stress file)
      "flexstress-sim") mk "$runs" ; rm -f "$runs/beam/harm1p5_damped/trajectory.h5" "$runs/beam/harm1p5_damped/stress.h5" ;;
      "flexstress-recover") mk "$runs" ; rm -f "$runs/beam/harm1p5_damped/stress.h5" ;;
    esac
    # Start make, wait for the stage's process, kill it after a random delay within its run time.
    case $stage in "flexstress-recover") max_ms=20 ;; *) max_ms=50 ;; esac
    make -s -f Makefile.pipeline BUILD="$BUILD" RUNS="$runs" QUIET=-q "$runs/$TARGET" > /dev/null 2>&1 &
    make_pid=$!
    pid=""
    for _ in $(seq 2000); do
      pid=$(pgrep -f "$BIN/$stage .*$runs" | head -1 || true)
      [ -n "$pid" ] && break
      kill -0 "$make_pid" 2>/dev/null || break
      sleep 0.001
    done
    if [ -n "$pid" ]; then
      sleep "0.0$(printf '%02d' $((RANDOM % max_ms)))"
      if kill -9 "$pid" 2>/dev/null; then hits=$((hits + 1)); fi
    fi
    wait "$make_pid" 2>/dev/null || true
    # make must now finish the pipeline and give the reference outputs.
    if ! mk "$runs"; then
      echo "FAIL: $stage kill $k: the rerun of make failed"; cat "$WORK/make.log"; failures=$((failures + 1)); continue
    fi
    if ! outputs "$runs" | cmp -s - "$WORK/ref.txt"; then
      echo "FAIL: $stage kill $k: outputs differ from the uninterrupted run"; failures=$((failures + 1))
    fi
    left=$(find "$runs" -name '*.partial-*' | wc -l)
    if [ "$left" -ne 0 ]; then
      echo "FAIL: $stage kill $k: $left partial file(s) left after the rerun"; failures=$((failures + 1))
    fi
  done
  echo "$stage: $KILLS runs, $hits killed while running, reruns bit-identical"
  [ "$hits" -ge $((KILLS / 2)) ] || { echo "FAIL: $stage: only $hits of $KILLS kills hit the running stage"; failures=$((failures + 1)); }
done
[ "$failures" -eq 0 ] && echo "kill test passed (seed $SEED)" || { echo "$failures failure(s)"; exit 1; }
