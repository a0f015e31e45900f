#!/usr/bin/env bash
# scripts/slurm-local end to end: a failed start cleans up after itself; a real start in the same
# directory reaches idle; a second start while it runs is refused without new daemons;
# `srun -N1 -n1 hostname` answers; 8 parallel `srun --exclusive -n1` steps inside one allocation
# all run (each writes a file), never more at once than the node has CPUs; an exit code passes
# through srun; stop (twice) ends every recorded PID, and no process the cluster started remains
# (processes that did not exist before the test and carry this cluster's SLURM_CONF or directory:
# compared by PID and start time, never by name). Prints start, stop and per-step srun times.
# Exit 77 (skip) when not root or the Slurm packages are missing (scripts/install-deps has them).
set -euo pipefail
cd "$(dirname "$0")/../.."
sl=scripts/slurm-local
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: slurm_local_test needs root"; exit 77; fi
for b in munged mungekey slurmctld slurmd sinfo srun salloc scancel; do
  command -v "$b" > /dev/null 2>&1 || [ -x "/usr/sbin/$b" ] || {
    echo "SKIP: $b missing (scripts/install-deps installs slurmctld slurmd slurm-client munge)"; exit 77; }
done

fail=0
bad() { echo "FAIL: $*"; fail=1; }
now() { date +%s%N; }
secs() { awk -v a="$1" -v b="$2" -v n="${3:-1}" 'BEGIN { printf "%.3f", (b - a) / 1e9 / n }'; }
starttime() {  # PID: sets ST to its kernel start time, empty when gone or a zombie (no forks)
  local stat f
  ST=
  { read -r stat < "/proc/$1/stat"; } 2> /dev/null || return 0
  read -r -a f <<< "${stat##*) }"
  [[ ${f[0]} == [ZX] ]] || ST=${f[19]}
}
declare -A before   # PID -> start time of every process before the test
for p in /proc/[0-9]*; do p=${p#/proc/}; starttime "$p"; before[$p]=$ST; done

work=$(mktemp -d /tmp/slurm-local-test-XXXXXX)
chmod 0755 "$work"
dir=$work/cluster
conf=$dir/slurm.conf
cleanup() {
  "$sl" stop "$dir" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP PIPE
s() { SLURM_CONF=$conf "$@"; }   # clients see this cluster; the test's own environment does not

ours() {  # processes new since the snapshot that belong to this cluster (its SLURM_CONF or its directory)
  local p env cmd
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [ "$p" != $$ ] && [ "$p" != "$BASHPID" ] || continue
    starttime "$p"
    [ -n "$ST" ] && [ "${before[$p]:-}" != "$ST" ] || continue
    env=$({ tr '\0' '\n' < "/proc/$p/environ"; } 2> /dev/null) || continue
    cmd=$({ tr '\0' ' ' < "/proc/$p/cmdline"; } 2> /dev/null) || continue
    if grep -qx "SLURM_CONF=$conf" <<< "$env" || [[ $cmd == *"$dir"* ]]; then
      echo "$p ${cmd:0:80}"
    fi
  done
}
check_pids_gone() {  # LABEL: every PID in dir/pids has ended
  local name pid st
  [ -s "$dir/pids" ] || { bad "$1: no PIDs recorded in $dir/pids"; return; }
  while read -r name pid st; do
    starttime "$pid"
    [ "$ST" = "$st" ] && bad "$1: $name (pid $pid) still running"
  done < "$dir/pids"
  return 0
}

# 1. a start that fails (no time to reach idle) stops what it started; stop afterwards is harmless
if SLURM_LOCAL_START_TIMEOUT=0 "$sl" start "$dir" > "$work/failed-start.log" 2>&1; then
  echo "note: start with a 0 s timeout reached idle at once; the failed-start check is skipped"
  "$sl" stop "$dir" > /dev/null 2>&1
else
  grep -q "start failed" "$work/failed-start.log" || { cat "$work/failed-start.log"; bad "failed start: no clear message"; }
  check_pids_gone "failed start"
  "$sl" stop "$dir" > /dev/null 2>&1 || bad "stop after a failed start exits non-zero"
fi

# 2. start, timed
t0=$(now)
if ! "$sl" start "$dir"; then
  echo "FAIL: start"; exit 1
fi
t1=$(now)
echo "start: $(secs "$t0" "$t1") s"
recorded=$(cat "$dir/pids")
[ "$(awk '{print $1}' <<< "$recorded" | tr '\n' ' ')" = "munged slurmctld slurmd " ] \
  || bad "recorded PIDs: $recorded"
key=$(stat -c '%U %a' "$dir/munge.key")
[ "$key" = "root 600" ] || bad "munge key is '$key', not 'root 600'"
[ "$(eval "$("$sl" env "$dir")"; echo "$SLURM_CONF")" = "$conf" ] || bad "env does not print SLURM_CONF=$conf"
"$sl" status "$dir" > "$work/status.log" 2>&1 || { cat "$work/status.log"; bad "status of a running cluster exits non-zero"; }
[ "$(grep -c ': running$' "$work/status.log")" -eq 3 ] || { cat "$work/status.log"; bad "status does not list 3 running daemons"; }

# the leftover check below must see the daemons while they run
running=$(ours)
while read -r name pid st; do
  grep -q "^$pid " <<< "$running" || bad "$name (pid $pid) not found as a process of this cluster"
done < "$dir/pids"

# 3. a second start while it runs: refused, same daemons, nothing new
n_ours=$(ours | wc -l)
if "$sl" start "$dir" > "$work/second-start.log" 2>&1; then
  bad "a second start while running succeeded"
fi
grep -q "already running" "$work/second-start.log" || { cat "$work/second-start.log"; bad "second start: no clear message"; }
[ "$(cat "$dir/pids")" = "$recorded" ] || bad "second start changed $dir/pids"
[ "$(ours | wc -l)" -eq "$n_ours" ] || { ours; bad "second start left new processes"; }

# 4. one step
out=$(s srun -N1 -n1 hostname 2> "$work/srun.err") || { cat "$work/srun.err"; bad "srun -N1 -n1 hostname failed"; }
[ "$out" = "$(hostname)" ] || bad "srun -N1 -n1 hostname printed '$out', not '$(hostname)'"

# 5. exit codes pass through srun
rc=0; s srun -N1 -n1 sh -c 'exit 3' 2> /dev/null || rc=$?
[ "$rc" -eq 3 ] || bad "srun of 'exit 3' exited $rc"

# 6. per-step cost: 10 bare sruns (a job each), 10 steps inside one allocation
n=10
t0=$(now)
for ((i = 0; i < n; i++)); do s srun -Q -N1 -n1 true || bad "srun true ($i) failed"; done
t1=$(now)
echo "srun -N1 -n1 true, a job each: $(secs "$t0" "$t1" $n) s per srun"
cpus=$(s sinfo -h -o %c | head -n1)
t0=$(now)
s salloc -Q -n "$cpus" bash -c "for ((i = 0; i < $n; i++)); do srun -N1 -n1 --exclusive true || exit 1; done" \
  2> "$work/salloc-seq.err" || { cat "$work/salloc-seq.err"; bad "sequential steps in one allocation failed"; }
t1=$(now)
echo "srun -N1 -n1 --exclusive true, steps of one allocation: $(secs "$t0" "$t1" $n) s per step (allocation included)"

# 7. 8 parallel steps in one allocation of all CPUs: each writes a file with its step id and times
mkdir "$work/out"
t0=$(now)
s salloc -Q -n "$cpus" bash -c '
  for i in 1 2 3 4 5 6 7 8; do
    srun -N1 -n1 --exclusive sh -c "a=\$(date +%s%N); sleep 0.5; echo \$SLURM_STEP_ID \$a \$(date +%s%N) > $0/step.\$1" sh "$i" &
  done
  wait' "$work/out" 2> "$work/salloc-par.err" || { cat "$work/salloc-par.err"; bad "8 parallel steps failed"; }
t1=$(now)
echo "8 parallel srun --exclusive steps (0.5 s each) on $cpus CPUs: $(secs "$t0" "$t1") s wall"
for i in 1 2 3 4 5 6 7 8; do
  [ -s "$work/out/step.$i" ] || bad "step $i wrote no file"
done
ids=$(cat "$work/out"/step.* 2> /dev/null | awk '{print $1}' | sort -u | wc -l)
[ "$ids" -eq 8 ] || bad "8 steps have $ids distinct step ids"
# the most steps running at one time: at most the CPUs (--exclusive gives each its own)
most=$(cat "$work/out"/step.* 2> /dev/null | awk '{ print $2, 1; print $3, -1 }' | sort -k1,1n -k2,2n |
       awk '{ c += $2; if (c > m) m = c } END { print m + 0 }')
echo "most steps at once: $most (CPUs $cpus)"
[ "$most" -le "$cpus" ] || bad "$most steps ran at once on $cpus CPUs"

# 8. stop, timed; twice; nothing left
t0=$(now)
"$sl" stop "$dir" || bad "stop exits non-zero"
t1=$(now)
echo "stop: $(secs "$t0" "$t1") s"
check_pids_gone "stop"
"$sl" stop "$dir" > /dev/null 2>&1 || bad "a second stop exits non-zero"
"$sl" status "$dir" > /dev/null 2>&1 && bad "status of a stopped cluster exits 0"
left=
for ((i = 0; i < 50; i++)); do   # steps' slurmstepd end on their own shortly after slurmd
  left=$(ours)
  [ -z "$left" ] && break
  sleep 0.2
done
[ -z "$left" ] || bad "processes of the cluster left after stop: $left"

[ $fail -eq 0 ] && echo "slurm_local_test: passed"
exit $fail
