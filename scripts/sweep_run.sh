#!/usr/bin/env bash
# One stage of a sweep variant: runs the command, keeps its stderr, and on failure leaves it in
# LOG (the aggregate records it as the variant's error); on success LOG is removed.
# Usage: scripts/sweep_run.sh LOG COMMAND [ARGS...]
set -uo pipefail
log=$1
shift
mkdir -p "$(dirname "$log")"
rm -f "$log".partial-*  # of a killed earlier run of this stage (make runs a stage once at a time)
tmp="$log.partial-$$"
"$@" 2> >(tee "$tmp" >&2)
rc=$?
wait
if [ "$rc" -eq 0 ]; then
  rm -f "$tmp" "$log"
else
  { echo "exit $rc: $*"; cat "$tmp"; } > "$log"
  rm -f "$tmp"
fi
exit "$rc"
