#!/usr/bin/env bash
# libFuzzer over every reader (docs/reliability-tooling.md, "Fuzzing and sanitizers").
#
# Usage: scripts/fuzz.sh TARGET|all [EXECUTIONS]      (EXECUTIONS default 2000, per target)
#   scripts/fuzz.sh all 2000          what `make -f Makefile.pipeline fuzz` runs
#   scripts/fuzz.sh scene 1000000     one target, a longer run
#   scripts/fuzz.sh list              the targets
# Steps: bring the shared sanitized build FUZZ_BUILD up to date (scripts/configure-sanitized,
# FLEXSTRESS_FUZZ=ON; the targets link -fsanitize=fuzzer); write the fuzz data and the seeds
# (the pipelines' inputs, tests/data, tests/fuzz/seeds, and small HDF5 and CSV files written by the tools of this build);
# replay the reproducers under tests/fuzz/regressions/; fuzz each target for EXECUTIONS
# executions, JOBS targets at a time; replay and classify every finding (tests/fuzz/triage.py).
# A finding is a crash, an abort, an exception other than InputError / NumericalError, an ASan /
# UBSan / leak report, an input slower than FUZZ_TIMEOUT seconds or one that allocates more than
# FUZZ_MEMORY_MB. The run fails on a finding in flexstress code ("reader") or a reproducer of
# tests/fuzz/regressions/TARGET/ that fails again; faults inside the system HDF5 library on
# corrupt files ("libhdf5") are listed and do not fail it. Each finding is kept as
# FUZZ_BUILD/fuzz-findings/TARGET/{crash,leak,timeout,oom}-* with its report (.txt).
#
# Environment: FUZZ_BUILD (build-san), JOBS (2: build jobs and targets at a time), SANITIZE_CXX
# (clang++-16), FUZZ_TIMEOUT (10), FUZZ_MEMORY_MB (2048), FUZZ_MAX_TIME (seconds per target, 0:
# no limit), FUZZ_SEED (1: libFuzzer's seed, fixed so that a run is reproducible), FUZZ_SKIP_BUILD=1
# (reuse the build). The corpus grows in FUZZ_BUILD/fuzz-corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
targets=(body_model mesh_gmsh mesh_abaqus scene stress_points fatigue trajectory_csv modes_h5 influence_h5
         trajectory_h5 stress_h5)
if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,/^set -euo/p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'
  exit 2
fi
if [ "$1" = "list" ]; then
  printf '%s\n' "${targets[@]}"
  exit 0
fi
if [ "$1" = "all" ]; then
  selected=("${targets[@]}")
else
  [[ " ${targets[*]} " == *" $1 "* ]] || { echo "fuzz.sh: unknown target '$1' (targets: ${targets[*]})" >&2; exit 2; }
  selected=("$1")
fi
runs=${2:-2000}
build=${FUZZ_BUILD:-build-san}
jobs=${JOBS:-2}
timeout=${FUZZ_TIMEOUT:-10}
memory=${FUZZ_MEMORY_MB:-2048}
max_time=${FUZZ_MAX_TIME:-0}
seed=${FUZZ_SEED:-1}
start=$(date +%s)

# --- build ------------------------------------------------------------------------------------
if [ "${FUZZ_SKIP_BUILD:-0}" != 1 ]; then
  # The build `make sanitize` shares (scripts/configure-sanitized); after it, only a no-op here.
  scripts/configure-sanitized "$build"
  cmake --build "$build" -j"$jobs" --target flexstress_fuzz flexstress-fea flexstress-sim flexstress-recover
  echo "fuzz: build took $(($(date +%s) - start)) s"
fi
bin=$root/$build/bin
data=$root/$build/fuzz-data
seeds=$root/$build/fuzz-seeds
work=$root/$build/fuzz-work
findings=$root/$build/fuzz-findings
export FLEXSTRESS_FUZZ_DATA=$data
export FLEXSTRESS_FUZZ_TMP=$root/$build/fuzz-tmp
# The runtimes' defaults under libFuzzer, spelled out: the first report is fatal, leaks count.
# A small quarantine: ASan keeps freed blocks (256 MB by default), and HDF5's large temporary
# buffers on corrupt files filled it past the memory limit, an "out-of-memory" with 26 MB live.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:check_initialization_order=1:quarantine_size_mb=64"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# --- fuzz data and seeds ------------------------------------------------------------------------
seeds_start=$(date +%s)
rm -rf "$data" "$seeds" "$work" "$FLEXSTRESS_FUZZ_TMP"
mkdir -p "$data" "$work" "$FLEXSTRESS_FUZZ_TMP"
for t in "${targets[@]}"; do mkdir -p "$seeds/$t"; done
q=-q
fea=$bin/flexstress-fea sim=$bin/flexstress-sim recover=$bin/flexstress-recover
tool() { "$@" 2> "$work/tool.log" || { echo "fuzz.sh: seed command failed: $*" >&2; cat "$work/tool.log" >&2; exit 1; }; }
# Small files of every HDF5 kind, by the tools. The beam and the four-bar links with few modes;
# short runs (a few dozen steps); the nodal four-bar at 4 elements per link; the solid block.
tool "$fea" modes --model pipelines/beam/beam.toml --set modes.count=4 -o "$data/beam_modes.h5" \
  --influence "$work/beam_influence.h5" $q
for l in coupler follower; do
  tool "$fea" modes --model pipelines/fourbar/$l.toml --set modes.count=2 -o "$data/${l}_modes.h5" \
    --influence "$work/${l}_influence.h5" $q
  cp pipelines/fourbar/$l.toml "$data/$l.toml"
done
# The HDF5 seeds are the smallest files of each kind (a fuzzed file is mostly raw numbers; the
# smaller it is, the more of each mutation lands in the structure): 4-element links, 1-2 modes.
tiny4=(--set mesh.line.elements=4 --set supports.2.node=5)
tool "$fea" modes --model pipelines/beam/beam.toml "${tiny4[@]}" --set 'influence.load_nodes=[3]' --set modes.count=2 \
  -o "$work/tiny_beam_modes.h5" --influence "$work/tiny_beam_influence.h5" $q
tool "$fea" modes --model pipelines/fourbar/coupler.toml "${tiny4[@]}" --set 'influence.load_nodes=[1, 5]' \
  --set point_masses.2.node=5 --set modes.count=1 -o "$work/tiny_coupler_modes.h5" --influence "$work/tiny_coupler_influence.h5" $q
cp tests/data/solid/block_hex20.msh "$data/coupler.msh"  # for pipelines/fourbar/solid/coupler.toml
cp tests/data/solid/block_hex20.msh tests/data/solid/block_hex20.inp tests/data/solid/block_tet10.msh \
   tests/data/solid/block_tet10.inp "$data/"
printf 't_s,value\n0,0\n0.05,1.8\n0.1,3.56\n0.2,7.12\n' > "$data/driver.csv"
printf '# a load table\nt_s,value\n0,0\n0.01,1\n0.02,0.5\n0.05,-0.25\n' > "$data/load.csv"
tool "$fea" modes --model tests/fuzz/seeds/body_model/block_hex20_msh.toml --set mesh.file="$data/block_hex20.msh" \
  --set modes.count=1 -o "$work/block_modes.h5" $q
tool "$sim" --scene pipelines/beam/scenes/step_damped.toml --modes beam="$data/beam_modes.h5" \
  --set time.t_end_cycles=0.25 --set time.outputs_per_cycle=40 -o "$work/beam_trajectory.h5" \
  --csv beam="$work/beam_trajectory.csv" $q
fourbar_modes=(--modes coupler="$data/coupler_modes.h5" --modes follower="$data/follower_modes.h5")
tool "$sim" --scene pipelines/fourbar/scene.toml "${fourbar_modes[@]}" --set time.t_end_cycles=0.05 \
  -o "$work/fourbar_trajectory.h5" --csv coupler="$work/fourbar_coupler.csv" $q
tool "$sim" --scene pipelines/fourbar/scene.toml "${fourbar_modes[@]}" --set time.t_end_cycles=0.05 \
  --set bodies.coupler.type=rigid --set bodies.follower.type=rigid -o "$work/fourbar_rigid_trajectory.h5" \
  --csv follower="$work/fourbar_rigid_follower.csv" $q
tool "$fea" model --model pipelines/fourbar/coupler.toml --set mesh.line.elements=4 --set supports.2.node=5 \
  --set 'influence.load_nodes=[1, 5]' --set point_masses.2.node=5 -o "$work/coupler4.toml" $q
tool "$fea" model --model pipelines/fourbar/follower.toml --set mesh.line.elements=4 --set supports.2.node=5 \
  --set 'influence.load_nodes=[1, 5]' -o "$work/follower4.toml" $q
tool "$sim" --scene pipelines/fourbar/scene.toml --set time.t_end_cycles=0.02 \
  --set bodies.coupler.type=nodal_beam --set bodies.coupler.model="$work/coupler4.toml" \
  --set bodies.follower.type=nodal_beam --set bodies.follower.model="$work/follower4.toml" \
  --set joints.C.node1=5 --set joints.C.node2=5 -o "$work/fourbar_nodal_trajectory.h5" $q
# The same in the spatial formulation: spatial nodal beams (layout "spatial", quaternion nodes).
tool "$sim" --scene pipelines/fourbar/scene.toml --set time.t_end_cycles=0.01 --set scene.formulation=spatial \
  --set bodies.coupler.type=nodal_beam --set bodies.coupler.model="$work/coupler4.toml" \
  --set bodies.follower.type=nodal_beam --set bodies.follower.model="$work/follower4.toml" \
  --set joints.C.node1=5 --set joints.C.node2=5 -o "$work/fourbar_spatial_nodal_trajectory.h5" $q
tool "$recover" --trajectory "$work/beam_trajectory.h5" --influence "$work/beam_influence.h5" \
  --points pipelines/beam/points.toml -o "$work/beam_stress.h5" --csv "$work/beam_stress.csv" $q
tool "$recover" --trajectory "$work/fourbar_trajectory.h5" --influence "$work/coupler_influence.h5" \
  --influence "$work/follower_influence.h5" --points pipelines/fourbar/points.toml --methods mam,mdm --hotspots 2 \
  --fatigue pipelines/fourbar/solid/fatigue.toml -o "$work/fourbar_stress.h5" --csv "$work/fourbar_stress.csv" $q
tool "$recover" --trajectory "$work/fourbar_nodal_trajectory.h5" --points pipelines/fourbar/points.toml \
  --set points.coupler_mid.element=2 --set points.follower_mid.element=2 -o "$work/fourbar_nodal_stress.h5" \
  --csv "$work/fourbar_nodal_stress.csv" $q
# External CSV trajectories without the rates the reader then derives (the worked example of
# docs/file-formats.md §6), beside the ones sim wrote.
fp=$(grep -m1 '^# fingerprint:' "$work/fourbar_coupler.csv" | sed 's/^# fingerprint: //')
for omit in ad,add wd; do
  tool /usr/bin/python3 scripts/write_external_trajectory.py --fingerprint "$fp" --omega-rad-s 50 120 \
    --samples-per-period 10 --omit "$omit" --csv "$work/external_omit_${omit/,/_}.csv"
done
seed() {  # TARGET FILE...: copies each file, named after its path (pipelines/beam/points.toml -> pipelines_beam_points.toml)
  local t=$1 f
  shift
  for f in "$@"; do
    f=${f#"$root"/}
    cp "$f" "$seeds/$t/$(echo "$f" | sed "s|^$build/||; s|/|_|g")"
  done
}
pipeline_toml=(pipelines/*/*.toml pipelines/*/*/*.toml)
for t in body_model scene stress_points fatigue; do seed $t "${pipeline_toml[@]}" tests/fuzz/seeds/$t/*.toml; done
seed body_model "$work/coupler4.toml" "$work/follower4.toml"
seed mesh_gmsh tests/data/solid/*.msh tests/data/nafems/le10_hex20_h0.3.msh
seed mesh_abaqus tests/data/solid/*.inp tests/data/nafems/*.inp
seed trajectory_csv "$work"/*.csv
rm -f "$seeds/trajectory_csv/"*stress.csv
seed modes_h5 "$data/beam_modes.h5" "$work"/tiny_*_modes.h5 "$work/block_modes.h5"
seed influence_h5 "$work"/tiny_*_influence.h5
seed trajectory_h5 "$work"/*_trajectory.h5
seed stress_h5 "$work"/*_stress.h5
# Dictionaries for the text formats: the keys, table headers and string values of the seeds.
for t in body_model scene stress_points fatigue; do
  cat "$seeds/$t"/*.toml | sed 's/#.*//' | grep -oE '^\s*\[\[?[A-Za-z_.]+\]\]?|^\s*[A-Za-z_0-9]+\s*=|"[^"]*"' \
    | sed -E 's/^\s+//; s/\s*=$/ = /' | sort -u | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$work/$t.dict"
done
for t in mesh_gmsh mesh_abaqus; do
  cat "$seeds/$t"/* | grep -oE '^\$[A-Za-z]+|^\*[A-Za-z ]+|[A-Z]+=[A-Za-z0-9_]+' | sort -u \
    | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$work/$t.dict"
done
cat "$seeds/trajectory_csv"/* | grep -oE '^# [a-z_]+: |[A-Za-z_0-9/]+' | sort -u | awk 'NR <= 400' \
  | sed 's/\\/\\\\/g; s/"/\\"/g; s/.*/"&"/' > "$work/trajectory_csv.dict"
echo "fuzz: data and seeds took $(($(date +%s) - seeds_start)) s ($(du -sh "$seeds" | cut -f1))"

# --- regressions and fuzzing ----------------------------------------------------------------------
# Every finding is replayed alone and classified by tests/fuzz/triage.py: "reader" (flexstress
# code: fails the run), "libhdf5" (a fault inside the system HDF5 library on a corrupt file: listed,
# does not fail), "not-reproduced". The fuzzer runs in fork mode, so that it goes on after a
# finding and every one is kept.
replay() {  # TARGET FILE REPORT: runs one input alone; prints the triage line
  local line
  ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0:max_allocation_size_mb=$memory" timeout $((3 * timeout + 30)) "$bin/fuzz_$1" -timeout="$timeout" \
    -rss_limit_mb="$memory" -malloc_limit_mb="$memory" "$2" > "$3" 2>&1 || true
  line=$(/usr/bin/python3 tests/fuzz/triage.py "$3" "$root/")
  # libFuzzer prints a timeout's stack from its alarm handler, by frame pointers, which stop at the
  # first frame without one (inside libhdf5 or libc): "<empty stack>", which the triage must count
  # as ours. Such a timeout is run again without libFuzzer's timer and stopped by SIGABRT, whose
  # ASan handler unwinds from the interrupted code by its unwind tables: the real stack. That
  # unwinding fails at some interrupted instructions (3 runs in 4 on a libhdf5 hang), so up to 10
  # tries; a hang still without a stack after them stays counted as ours.
  local empty tab try
  tab=$(printf '\t')
  empty="reader${tab}timeout${tab}timeout${tab}-"
  for try in 1 2 3 4 5 6 7 8 9 10; do
    [ "$line" = "$empty" ] || break
    ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0:handle_abort=1:fast_unwind_on_fatal=0" timeout -s ABRT $((2 * timeout + 5)) \
      "$bin/fuzz_$1" -timeout=0 -rss_limit_mb="$memory" -malloc_limit_mb="$memory" "$2" > "$3.abrt" 2>&1 || true
    { echo; echo "--- try $try: the same input stopped by SIGABRT after $((2 * timeout + 5)) s (the hang's stack):"; cat "$3.abrt"; } > "$3.try"
    rm -f "$3.abrt"
    line=$(/usr/bin/python3 tests/fuzz/triage.py "$3.try" "$root/" | sed "s/${tab}ABRT${tab}ABRT/${tab}timeout${tab}timeout/")
    # An input that ends before the signal was slow, not hung: the first report stands.
    grep -q "ERROR: AddressSanitizer: ABRT" "$3.try" || line=$empty
    cat "$3.try" >> "$3"
    rm -f "$3.try"
    [[ "$line" == *"${tab}-" ]] && line=$empty
  done
  echo "$line"
}
run_target() {  # TARGET: replays its reproducers, fuzzes it, triages what it found; output to $work/TARGET.out
  local t=$1 exe=$bin/fuzz_$1 f cls kind sig where replayed=0 hdf5_known=0 failed=0 reader=0 hdf5=0 other=0
  local -A seen=()
  mkdir -p "$findings/$t"
  # Reproducers of reader bugs must run clean; those of libhdf5 faults are replayed for the record.
  for f in tests/fuzz/regressions/"$t"/* tests/fuzz/regressions/libhdf5/"$t"/*; do
    [ -f "$f" ] || continue
    replayed=$((replayed + 1))
    IFS=$'\t' read -r cls kind sig where < <(replay "$t" "$f" "$work/$t.replay.log")
    if [[ "$f" == */libhdf5/* ]]; then
      [ "$cls" = libhdf5 ] && hdf5_known=$((hdf5_known + 1))
      [ "$cls" = reader ] && { echo "fuzz: FAIL: $t: $f now fails in flexstress code: $sig ($where)"; failed=1; }
    elif [ "$cls" != not-reproduced ]; then
      echo "fuzz: FAIL: $t: regression $f fails again: $cls: $sig ($where)"
      failed=1
    fi
  done
  local corpus=$root/$build/fuzz-corpus/$t
  mkdir -p "$corpus"
  # A fixed seed (FUZZ_SEED) makes a run reproducible: CI's short run finds what it found before;
  # new findings come from longer runs and other seeds, and become reproducers.
  local args=(-seed="$seed" -timeout="$timeout" -rss_limit_mb="$memory" -malloc_limit_mb="$memory" -runs="$runs" -max_total_time="$max_time"
              -artifact_prefix="$findings/$t/" -report_slow_units=$((timeout / 2 + 1))
              -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  [ -s "$work/$t.dict" ] && args+=(-dict="$work/$t.dict")
  find "$findings/$t" -maxdepth 1 -type f -name '*-*' ! -name '*.txt' | sort > "$work/$t.before"
  local t0 elapsed execs
  t0=$(date +%s)
  "$exe" "${args[@]}" "$corpus" "$seeds/$t" > "$findings/$t.log" 2>&1 || true
  elapsed=$(($(date +%s) - t0))
  execs=$(grep -oE 'fuzzed for [0-9]+ iterations' "$findings/$t.log" | tail -1 | grep -oE '[0-9]+' || true)
  [ -n "$execs" ] || execs=$(grep -oE '^#[0-9]+' "$findings/$t.log" | tail -1 | tr -d '#' || true)
  while read -r f; do
    [[ "$(basename "$f")" == slow-unit-* ]] && continue
    IFS=$'\t' read -r cls kind sig where < <(replay "$t" "$f" "$f.txt")
    case $cls in
      reader) reader=$((reader + 1)) ;;
      libhdf5) hdf5=$((hdf5 + 1)) ;;
      *) other=$((other + 1)) ;;
    esac
    if [ -z "${seen[$cls|$sig]:-}" ]; then
      seen[$cls|$sig]=1
      echo "fuzz: $t: $cls: $sig ($where): $f"
    fi
  done < <(find "$findings/$t" -maxdepth 1 -type f -name '*-*' ! -name '*.txt' | sort | comm -13 "$work/$t.before" -)
  printf '%-15s %9s executions %5s s  %2s reproducers replayed (%s in libhdf5)  new: %s reader, %s libhdf5, %s not reproduced\n' \
    "$t" "${execs:-?}" "$elapsed" "$replayed" "$hdf5_known" "$reader" "$hdf5" "$other" > "$work/$t.summary"
  [ "$reader" -eq 0 ] || { echo "fuzz: FAIL: $t: $reader findings in flexstress code ($findings/$t/*.txt)"; failed=1; }
  echo "$failed" > "$work/$t.status"
}
# JOBS targets at a time (each is one process: libFuzzer's fork mode runs one job).
running=0
for t in "${selected[@]}"; do
  run_target "$t" > "$work/$t.out" 2>&1 &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
status=0
for t in "${selected[@]}"; do
  cat "$work/$t.out"
  [ "$(cat "$work/$t.status" 2> /dev/null || echo 1)" = 0 ] || status=1
done
summary=()
for t in "${selected[@]}"; do summary+=("$(cat "$work/$t.summary" 2> /dev/null || echo "$t: no summary")"); done
echo "fuzz: summary (seeds in $seeds, findings and their reports in $findings):"
printf '  %s\n' "${summary[@]}"
echo "fuzz: total $(($(date +%s) - start)) s"
exit $status
