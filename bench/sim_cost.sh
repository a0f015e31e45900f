#!/usr/bin/env bash
# Cost of flexstress-sim over damping and modes (issue 11, item 2): the slider-crank
# (pipelines/slider_crank) and the paper's four-bar (pipelines/fourbar) for modal damping 0, 1, 2,
# 3, 5, 10 % and 1, 2, 4, 8 modes per flexible link, at rtol 1e-6, 1e-8, 1e-10 (atol = rtol / 100).
# Each cell runs in the same run with the defaults (the equilibrated LU, the automatic BDF order
# limit, IDA's step growth 2) and the baseline, as before issue 11 (`time.equilibrate=false`,
# `time.automatic_order=false`: SUNDIALS' dense LU and the fixed order limit 4); VARIANTS="limited"
# adds growth 1.5 with the automatic order limit and the plain LU (the variant of the first run). A row is one scene,
# tolerance, variant and number of modes over its damping cells; the figure of merit is the worst
# cell over the cheapest cell of the row (target: at most 3). Cells are cut at CAP seconds (printed as
# >CAP). Prints wall time per cell (the simulation's own "integrated to" figure) and steps.
# VARIANTS="alpha" runs the generalised-alpha integrator instead, at ALPHA_STEPS steps per output
# (default 1; rho_inf 0.8; no tolerance, so one table per scene), and prints with each cell the
# error of the first mode's coordinate against IDA at rtol REF_RTOL of the same cell, in % of its
# range (worst flexible body; the reference: 1e-11 with the defaults, cut at 3 CAP, "-" where it
# was cut); ERRORS=1 prints that error for every variant.
# VARIANTS="scaled_atol" is the defaults with scaled absolute tolerances
# (`time.error_weights=scaled`: a mode's velocity gets omega times its coordinate's atol).
# Usage: bench/sim_cost.sh [build-dir]     (CAP=60, SCENES="slider_crank fourbar", RTOLS="1e-6 1e-8 1e-10")
set -euo pipefail
BUILD=${1:-build}
SIM=$BUILD/bin/flexstress-sim
FEA=$BUILD/bin/flexstress-fea
CAP=${CAP:-60}
SCENES=${SCENES:-slider_crank fourbar}
RTOLS=${RTOLS:-1e-6 1e-8 1e-10}
DAMPING=(0 0.01 0.02 0.03 0.05 0.10)
MODES=(1 2 4 8)
DIR=$(mktemp -d /tmp/flexstress-sim-cost.XXXXXX)
trap 'rm -rf "$DIR"' EXIT
echo "flexstress-sim cost over damping and modes, $(date -u +%Y-%m-%d), $(nproc) cores, OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}, cap ${CAP} s"
# 8 modes of every flexible link, once.
declare -A links=([slider_crank]="rod" [fourbar]="coupler follower")
for scene in $SCENES; do
  for l in ${links[$scene]}; do
    "$FEA" modes -q --model "pipelines/$scene/$l.toml" --set modes.count=8 -o "$DIR/${scene}_$l.h5"
  done
done
cell() {  # scene rtol damping modes variant -> "seconds steps" (or ">CAP -")
  local scene=$1 rtol=$2 zeta=$3 m=$4 variant=$5 args=() l line
  case $variant in
    baseline) args+=(--set time.equilibrate=false --set time.automatic_order=false) ;;
    limited) args+=(--set time.equilibrate=false --set time.max_step_growth=1.5 --set time.automatic_order=true) ;;
    scaled_atol) args+=(--set time.error_weights=scaled) ;;
    alpha) args+=(--set time.integrator=generalized_alpha --set "time.step_s=$(awk -v h="${output_step[$scene]}" \
                    -v k="${ALPHA_STEPS:-1}" 'BEGIN { printf "%.17g", h / k }')") ;;
  esac
  for l in ${links[$scene]}; do
    args+=(--modes "$l=$DIR/${scene}_$l.h5" --set "bodies.$l.modes_used=$m" --set "bodies.$l.damping_ratio=$zeta")
  done
  local out=$DIR/t.h5
  [ "$variant" = reference ] && out=$DIR/ref_${scene}_${zeta}_$m.h5
  local cap=$CAP
  [ "$variant" = reference ] && cap=$((3 * CAP))
  if line=$(timeout "$cap" "$SIM" --scene "pipelines/$scene/scene.toml" "${args[@]}" -o "$out" \
              --rtol "$rtol" --atol "$(awk -v r="$rtol" 'BEGIN { print r / 100 }')" 2>&1 | grep 'integrated to'); then
    echo "$(sed -E 's/.* ([0-9.e+-]+) s; max constraint.*/\1/' <<< "$line") $(sed -E 's/.*: ([0-9]+) steps.*/\1/' <<< "$line")"
    if [ "$variant" = alpha ] || { [ "${ERRORS:-0}" = 1 ] && [ "$variant" != reference ]; }; then
      [ -f "$DIR/ref_${scene}_${zeta}_$m.h5" ] || { echo "-" >> "$DIR/errors"; return; }  # its reference ran past 3 CAP
      /usr/bin/python3 - "$out" "$DIR/ref_${scene}_${zeta}_$m.h5" <<'PY' >> "$DIR/errors"
import h5py, numpy as np, sys
a, r = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
worst = 0.0
for b in r["bodies"]:
    ref = r["bodies"][b]["a"][()]
    if ref.shape[1] == 0:
        continue
    x = a["bodies"][b]["a"][()][:, 0]
    worst = max(worst, float(np.abs(x - ref[:, 0]).max() / np.ptp(ref[:, 0])))
print("%.2g" % (100 * worst))
PY
    fi
  else
    echo ">$CAP -"
  fi
}
# The generalised-alpha cells' step: an output step of each scene (its outputs_per_cycle over its
# crank period), and the references of the errors, IDA at rtol REF_RTOL.
declare -A output_step=([slider_crank]=$(awk 'BEGIN { printf "%.17g", 2 * 3.141592653589793 / 150 / 360 }')
                        [fourbar]=$(awk 'BEGIN { printf "%.17g", 60 / 340 / 360 }'))
if [[ " ${VARIANTS:-} " == *" alpha "* ]] || [ "${ERRORS:-0}" = 1 ]; then
  for scene in $SCENES; do
    for m in "${MODES[@]}"; do
      for z in "${DAMPING[@]}"; do cell "$scene" "${REF_RTOL:-1e-11}" "$z" "$m" reference > /dev/null; done
    done
  done
fi
for scene in $SCENES; do
  for rtol in $RTOLS; do
    for variant in ${VARIANTS:-defaults baseline}; do
      # generalised-alpha has no tolerance: one table per scene.
      if [ "$variant" = alpha ] && [ "$rtol" != "${RTOLS%% *}" ]; then continue; fi
      case $variant in
        defaults) label="defaults (equilibrated LU, automatic order)" ;;
        baseline) label="baseline (plain LU, fixed order limit 4)" ;;
        limited) label="limited (plain LU, step growth 1.5, automatic order)" ;;
        scaled_atol) label="scaled atol (a mode's velocity: omega atol)" ;;
        alpha) label="generalised-alpha, ${ALPHA_STEPS:-1} step(s) per output, rho_inf 0.8 (cell: wall [s] (steps) mode-1 error [%])" ;;
      esac
      if [ "${ERRORS:-0}" = 1 ] && [ "$variant" != alpha ]; then label="$label (cell: wall [s] (steps) mode-1 error [%])"; fi
      echo
      echo "$scene, rtol $rtol, $label: wall [s] (steps)"
      printf '%-8s' "modes"
      for z in "${DAMPING[@]}"; do printf '%18s' "zeta $z"; done
      echo
      for m in "${MODES[@]}"; do
        printf '%-8s' "$m"
        best=1e30 worst=0 capped=0
        for z in "${DAMPING[@]}"; do
          : > "$DIR/errors"
          read -r s n <<< "$(cell "$scene" "$rtol" "$z" "$m" "$variant")"
          if [ -s "$DIR/errors" ]; then
            printf ' %25s' "$s ($n) $(cat "$DIR/errors")"
          else
            printf '%18s' "$s ($n)"
          fi
          if [[ "$s" == '>'* ]]; then capped=1; s=$CAP; fi
          best=$(awk -v a="$best" -v b="$s" 'BEGIN { print (b < a) ? b : a }')
          worst=$(awk -v a="$worst" -v b="$s" 'BEGIN { print (b > a) ? b : a }')
        done
        # The row's figure of merit: its worst cell over its cheapest (target: at most 3).
        printf '   worst/cheapest %s%.1f\n' "$([ $capped = 1 ] && echo '>' || true)" "$(awk -v a="$worst" -v b="$best" 'BEGIN { print a / b }')"
      done
    done
  done
done
