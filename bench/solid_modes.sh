#!/usr/bin/env bash
# Benchmark of flexstress-fea on solid meshes (issue 14) against CalculiX in the same run.
# The part: the connecting rod of bench/solid/conrod.geo (10-node tetrahedra), meshed by Gmsh at
# about 30k, 100k and 300k dofs; the big-end bore held, the small end coupled to an interface
# node (bench/solid/conrod.toml). flexstress-fea: `modes` (10 modes) and `influence` (the general
# case set: 12 rigid-body + 9 x 10 deformation-inertia + 6 interface cases = 108), stresses at
# every node, as two commands and as one (`modes --influence`: one mesh reading, assembly and
# factorisation for both). CalculiX (the baseline): one *FREQUENCY step (10 modes) and one *GREEN step with 108
# unit loads (its fastest way to many load cases: one factorisation), displacements and stresses
# at every node, on the same mesh (bench/solid/ccx_deck.py). Printed: wall time and peak memory
# of each, the ratio, and the largest relative difference of the 10 frequencies (ccx prints 7
# digits); the ratio is CalculiX's time over the one-run time (in brackets: over the two commands').
# Then flexstress alone at ~100k dofs with small pages (FLEXSTRESS_HUGEPAGES=0), and the
# 10000-element beam of the issue (modes in under 1 s).
# Usage: bench/solid_modes.sh [build-dir]     (SIZES="0.0043 0.0026" for a subset; mesh size h in m)
set -euo pipefail
BUILD=${1:-build}
FEA=$(realpath "$BUILD/bin/flexstress-fea")
PY=${PY:-/usr/bin/python3}
HERE=$(cd "$(dirname "$0")" && pwd)
SIZES=${SIZES:-0.0043 0.0026 0.00175}
DIR=$(mktemp -d /tmp/flexstress-bench.XXXXXX)
trap 'rm -rf "$DIR"' EXIT

echo "flexstress-fea solid benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}," \
     "transparent huge pages: $(sed -E 's/.*\[(.*)\].*/\1/' /sys/kernel/mm/transparent_hugepage/enabled)"
ccx_version=$(ccx -v 2>/dev/null | grep -o 'Version [0-9.]*' | head -1) || true
echo "baseline: CalculiX ccx ${ccx_version:-(version unknown)}, one *FREQUENCY + one *GREEN step, same mesh and supports"
# time_of CMD...: runs CMD, prints "seconds peak_MiB" on stdout, its output in $DIR/last.log
time_of() {
  /usr/bin/time -f "%e %M" -o "$DIR/time.txt" "$@" > "$DIR/last.log" 2>&1 || { cat "$DIR/last.log" >&2; exit 1; }
  awk '{ printf "%.2f %.0f\n", $1, $2 / 1024 }' "$DIR/time.txt"
}
printf '%8s %8s | %9s %9s %9s | %9s %9s | %9s %9s | %14s %10s\n' dofs elements "modes [s]" "infl [s]" "sum [s]" \
       "1 run [s]" "peak MiB" "ccx [s]" "ccx MiB" "ratio (2 cmds)" "freq diff"
for h in $SIZES; do
  d=$DIR/h$h
  mkdir -p "$d"
  gmsh -3 -setnumber h "$h" "$HERE/solid/conrod.geo" -o "$d/conrod.msh" -v 1 > /dev/null
  # The same mesh for both: Gmsh writes it again as .inp (nodes, elements, node sets).
  gmsh "$d/conrod.msh" -save -format inp -setnumber Mesh.SaveGroupsOfNodes 1 -o "$d/conrod.inp" -v 1 > /dev/null
  read -r tm mm < <(time_of "$FEA" modes --model "$HERE/solid/conrod.toml" --set "mesh.file=$d/conrod.inp" -o "$d/modes.h5")
  dofs=$(grep -o '[0-9]* dofs (' "$DIR/last.log" | grep -o '[0-9]*')
  elements=$(grep -o '[0-9]* elements' "$DIR/last.log" | head -1 | grep -o '[0-9]*')
  read -r ti mi < <(time_of "$FEA" influence --model "$HERE/solid/conrod.toml" --set "mesh.file=$d/conrod.inp" \
                    --modes "$d/modes.h5" -o "$d/influence.h5")
  cases=$(grep -o '[0-9]* static cases' "$DIR/last.log" | grep -o '[0-9]*')
  rm -f "$d/influence.h5"
  read -r to mo < <(time_of "$FEA" modes --model "$HERE/solid/conrod.toml" --set "mesh.file=$d/conrod.inp" -o "$d/modes1.h5" \
                    --influence "$d/influence1.h5")
  rm -f "$d/modes1.h5" "$d/influence1.h5"
  mkdir -p "$d/ccx"
  "$PY" "$HERE/solid/ccx_deck.py" deck "$d/conrod.inp" 10 "$cases" "$d/ccx/job.inp"
  read -r tc mc < <(cd "$d/ccx" && time_of ccx -i job)
  diff=$("$PY" "$HERE/solid/ccx_deck.py" compare "$d/ccx/job.dat" "$d/modes.h5")
  rm -rf "$d/ccx"
  total=$(awk -v a="$tm" -v b="$ti" 'BEGIN { printf "%.2f", a + b }')
  ratios=$(awk -v c="$tc" -v o="$to" -v t="$total" 'BEGIN { printf "%.2f (%.2f)", c / o, c / t }')
  printf '%8d %8d | %9.2f %9.2f %9.2f | %9.2f %9d | %9.2f %9d | %14s %10s\n' "$dofs" "$elements" "$tm" "$ti" "$total" \
         "$to" "$mo" "$tc" "$mc" "$ratios" "$diff"
done
# Small pages, at the middle size: what the re-exec with huge pages (common/tool_main.cpp) buys.
mid=$(echo "$SIZES" | awk '{ print $(int((NF + 1) / 2)) }')
d=$DIR/h$mid
read -r tm mm < <(FLEXSTRESS_HUGEPAGES=0 time_of "$FEA" modes --model "$HERE/solid/conrod.toml" --set "mesh.file=$d/conrod.inp" -o "$d/small.h5")
read -r ti mi < <(FLEXSTRESS_HUGEPAGES=0 time_of "$FEA" influence --model "$HERE/solid/conrod.toml" --set "mesh.file=$d/conrod.inp" \
                  --modes "$d/small.h5" -o "$d/small_influence.h5")
printf 'h = %s m with small pages (FLEXSTRESS_HUGEPAGES=0): modes %.2f s, influence %.2f s, total %.2f s\n' "$mid" "$tm" "$ti" \
       "$(awk -v a="$tm" -v b="$ti" 'BEGIN { print a + b }')"
# The issue's 10000-element beam (30000 dofs): modes in under 1 s; first frequency against the
# closed form of the simply supported Euler-Bernoulli beam.
BEAM=$HERE/../pipelines/beam/beam.toml
read -r tb mb < <(time_of "$FEA" modes --model "$BEAM" --set mesh.line.elements=10000 --set supports.2.node=10001 \
                  --set influence.load_nodes=[5001] -o "$DIR/beam.h5")
"$PY" - "$DIR/beam.h5" "$tb" "$mb" <<'PYEOF'
import sys, math, h5py
E, rho, b, h, L = 70e9, 2700.0, 0.020, 0.010, 1.0
f1 = math.pi / (2 * L**2) * math.sqrt(E * b * h**3 / 12 / (rho * b * h))
with h5py.File(sys.argv[1], "r") as f:
    w = f["/omega_rad_s"][:]
print("beam of 10000 elements (30003 dofs): modes %s s, peak %s MiB; f1 = %.6f Hz, closed form %.6f Hz (%+.2e)"
      % (sys.argv[2], sys.argv[3], w[0] / (2 * math.pi), f1, w[0] / (2 * math.pi) / f1 - 1))
PYEOF
