#!/usr/bin/env bash
# Reliability suite (issue 5): faults seen through the campaign manager, with the real solver.
#
#   campaign_faults.sh CAMPAIGN SLURRY [SUMMARY_FILE]
#
# 1. Two managers on one database at once (`submit -j 1` twice) while a reader loops
#    `campaign status` / `campaign results`: no "database is locked"/"busy" reaches any output, no
#    reader exits 4 (busy) or 5, every run ran exactly once (one attempt in the DB, one
#    "=== campaign attempt" in its stderr.log), PRAGMA integrity_check is ok, and every run's
#    series.csv and statistics equal those of an undisturbed single-manager campaign.
#    (tests/pipeline/pipe_integration.cpp TwoConcurrentManagersRunEachRunExactlyOnce covers two
#    managers with the fake solver; this adds the real solver and the concurrent reader.)
# 2. Disk full through the manager: the campaign root (database included) on a 300 kB tmpfs, then
#    a file-size limit (ulimit -f) on the manager and its solvers. Expect a clear error naming the
#    reason (the solver's "No space left on device"; SQLite's "database or disk is full", or "disk
#    I/O error" for EFBIG), integrity_check ok, no run left 'running' after the next command,
#    `retry --failed` finishing everything once space returns, and results identical to the
#    undisturbed campaign. (Before the manager ignored SIGXFSZ, ulimit -f killed it silently.)
# 3. A diverging run (numerics.speed_guard 0.015 trips at step 43 of 200): the solver stops at the
#    step the guard trips, the DB records state 'diverged' with the cause and that step, `retry
#    --failed` leaves it alone, `retry --diverged` runs it again (and it diverges at the same step).
#    (The fake-solver pipeline test DivergedRunShowsItsCauseAndIsNotRetriedBlindly covers the
#    manager's logic; this checks the real solver's stop and the recorded step end to end.)
#
# Prints "ok"/"FAIL" lines and finally
#   campaign faults: M faults injected, L runs lost, C results changed
# and, with SUMMARY_FILE, writes "campaign_faults 0 M L C" to it (bad inputs, faults, lost, changed).
set -u
CAMPAIGN=$(readlink -f "${1:?usage: campaign_faults.sh CAMPAIGN SLURRY [SUMMARY_FILE]}")
SLURRY=$(readlink -f "${2:?usage: campaign_faults.sh CAMPAIGN SLURRY [SUMMARY_FILE]}")
SUMMARY=${3:-}
export SLURRY_BIN=$SLURRY OMP_NUM_THREADS=1
command -v sqlite3 >/dev/null || { echo "campaign_faults: sqlite3 not found" >&2; exit 1; }
WORK=$(mktemp -d "${TMPDIR:-/tmp}/slurry_campaign_faults.XXXXXX")
cleanup() { mountpoint -q "$WORK/full" 2>/dev/null && umount "$WORK/full"; rm -rf "$WORK"; }
trap cleanup EXIT
T0=$SECONDS
faults=0 lost=0 changed=0 failures=0
check() {  # check COND MESSAGE
  if [[ $1 == 1 ]]; then echo "ok    $2"; else echo "FAIL  $2"; failures=$((failures + 1)); fi
}
yes_if() { "$@" && echo 1 || echo 0; }
q() { sqlite3 -batch -noheader "$1" "$2" 2>&1; }
camp() { "$CAMPAIGN" "$@"; }

# A campaign of N tiny runs (8x4x4 cells, ~85 particles, 200 steps, a restart file every 50).
write_spec() {  # write_spec FILE NAME ROOT SEEDS
  cat >"$1" <<EOF
name: $2
root: $3
base:
  suspension: {d_over_nx: 0.125}
  run: {duration: 4, sample_every: 0.1, restart_every: 1, threads: 1, progress_every: 1000}
sweep:
  run.seed: [$4]
EOF
}
SEEDS="1, 2, 3, 4, 5, 6"
NRUNS=6
# every run finished: done or not_steady (these short runs are too short to be steady)
finished_runs() { q "$1" "select count(*) from runs where state in ('done','not_steady')"; }
stats_of() { q "$1" "select run_id, observable, mean, err, window_start, n_samples from statistics order by 1, 2"; }
# same_results DB ROOT LABEL -> counts runs whose series.csv or statistics differ from the reference
same_results() {
  local db=$1 root=$2 label=$3 diff=0 id
  for id in $(q "$REF_DB" "select id from runs order by id"); do
    cmp -s "$root/$id/series.csv" "$REF_ROOT/$id/series.csv" || diff=$((diff + 1))
  done
  [[ $(stats_of "$db") == "$(stats_of "$REF_DB")" ]] || diff=$((diff + 1))
  check $((diff == 0)) "$label: series.csv of every run and the statistics identical to the undisturbed campaign"
  changed=$((changed + diff))
}

# ---------------------------------------------------------------------------------------------
# Reference: one manager, nothing disturbed
# ---------------------------------------------------------------------------------------------
mkdir -p "$WORK/ref"
REF_ROOT=$WORK/ref/root; REF_DB=$REF_ROOT/campaign.db
write_spec "$WORK/ref/spec.yaml" twins "$REF_ROOT" "$SEEDS"
(cd "$WORK/ref" && camp -q submit spec.yaml -j 2 --progress-every 0) >"$WORK/ref.out" 2>&1; rc=$?
check $((rc == 0 && $(finished_runs "$REF_DB") == NRUNS)) "reference campaign: $NRUNS runs finished (exit $rc)"
if [[ $rc != 0 ]]; then tail -n 5 "$WORK/ref.out"; exit 1; fi

# ---------------------------------------------------------------------------------------------
# 1. Two managers and a reader on one database
# ---------------------------------------------------------------------------------------------
C=$WORK/twins; mkdir -p "$C"
ROOT=$C/twins; DB=$ROOT/campaign.db  # under --runs-dir $C for the reader
write_spec "$C/spec.yaml" twins "$ROOT" "$SEEDS"
(cd "$C" && exec "$CAMPAIGN" submit spec.yaml -j 1 --progress-every 0 >"$C/m1.out" 2>"$C/m1.err") & m1=$!
(cd "$C" && exec "$CAMPAIGN" submit spec.yaml -j 1 --progress-every 0 >"$C/m2.out" 2>"$C/m2.err") & m2=$!
faults=$((faults + 1))  # the second manager
reads=0 bad_reads=0 first_ok=0
t_end=$((SECONDS + 300))
while kill -0 $m1 2>/dev/null || kill -0 $m2 2>/dev/null; do
  ((SECONDS > t_end)) && break
  [[ -f $DB ]] || { sleep 0.02; continue; }
  for cmd in "status twins" "results twins --format csv"; do
    (cd "$C" && camp --runs-dir "$C" $cmd) >>"$C/reader.out" 2>>"$C/reader.err"; rc=$?
    # before the first manager has recorded the campaign the name is unknown (exit 1)
    if [[ $rc == 0 || $rc == 3 ]]; then first_ok=1; reads=$((reads + 1))
    elif [[ $rc == 1 && $first_ok == 0 ]]; then :
    else bad_reads=$((bad_reads + 1)); echo "reader: '$cmd' exit $rc" >>"$C/reader.err"; fi
  done
done
wait $m1; rc1=$?; wait $m2; rc2=$?
check $((rc1 == 0 && rc2 == 0)) "two managers: both exit 0 (got $rc1, $rc2)"
check $((reads >= 4 && bad_reads == 0)) "reader: $reads status/results queries while runs finished, $bad_reads failed ($(grep -m1 'reader:' "$C/reader.err"))"
locked=$(cat "$C"/m1.* "$C"/m2.* "$C"/reader.* | grep -aic 'database is locked\|database is busy\|SQLITE_BUSY\|database busy')
check $((locked == 0)) "no 'database is locked'/'busy' in any manager's or the reader's output ($locked lines)"
check $(yes_if [ "$(q "$DB" 'PRAGMA integrity_check')" == ok ]) "two managers: PRAGMA integrity_check = $(q "$DB" 'PRAGMA integrity_check' | head -n1)"
runs_once=$(q "$DB" "select count(*) from (select run_id from attempts group by run_id having count(*) = 1)")
logs_once=0
for d in "$ROOT"/*/; do [[ $(grep -c '^=== campaign attempt' "$d/stderr.log" 2>/dev/null) == 1 ]] && logs_once=$((logs_once + 1)); done
check $((runs_once == NRUNS && logs_once == NRUNS && $(finished_runs "$DB") == NRUNS)) \
  "two managers: each of $NRUNS runs finished with exactly one attempt (DB: $runs_once, stderr.log: $logs_once)"
managers=$(q "$DB" "select count(distinct manager_pid) from attempts")
echo "info  two managers: runs shared between $managers manager process(es)"
lost=$((lost + NRUNS - $(finished_runs "$DB")))
same_results "$DB" "$ROOT" "two managers"

# ---------------------------------------------------------------------------------------------
# 2. Disk full through the manager
# ---------------------------------------------------------------------------------------------
# running_after DB CAMPAIGN_SPEC_DIR -> runs still 'running' after a read-only command (which
# recovers leases of dead managers)
still_running() { (cd "$2" && camp -q status spec.yaml >/dev/null 2>&1); q "$1" "select count(*) from runs where state = 'running'"; }
disk_case() {  # disk_case LABEL ROOT_PARENT LIMIT_KB(0 = none)
  local label=$1 parent=$2 limit=$3 dir=$WORK/$1 root db rc msg
  mkdir -p "$dir"; root=$parent/$label; db=$root/campaign.db
  write_spec "$dir/spec.yaml" twins "$root" "$SEEDS"
  if ((limit > 0)); then
    (cd "$dir" && ulimit -f "$limit" && camp submit spec.yaml -j 1 --progress-every 0) >"$dir/full.out" 2>"$dir/full.err"; rc=$?
  else
    (cd "$dir" && camp submit spec.yaml -j 1 --progress-every 0) >"$dir/full.out" 2>"$dir/full.err"; rc=$?
  fi
  faults=$((faults + 1))
  msg=$(grep -a -m1 -o 'No space left on device\|database or disk is full\|File too large\|disk I/O error' "$dir/full.err")
  check $((rc != 0 && rc != 4)) "$label: the manager stops with an error exit (got $rc)"
  check $(yes_if [ -n "$msg" ]) "$label: the error names the reason: $(grep -a -m1 'error\|failed' "$dir/full.err" | cut -c1-150)"
  check $(yes_if [ "$(q "$db" 'PRAGMA integrity_check')" == ok ]) "$label: PRAGMA integrity_check = $(q "$db" 'PRAGMA integrity_check' | head -n1)"
  local running; running=$(still_running "$db" "$dir")
  check $((running == 0)) "$label: no run left 'running' ($running); states: $(q "$db" "select group_concat(state, ' ') from runs")"
  [[ $label == disk_full ]] && mount -o remount,size=20m "$parent"  # space returns
  (cd "$dir" && camp -q submit spec.yaml -j 1 --progress-every 0) >>"$dir/resume.out" 2>&1
  (cd "$dir" && camp -q retry spec.yaml --failed --progress-every 0) >>"$dir/resume.out" 2>&1; rc=$?
  local done_n; done_n=$(finished_runs "$db")
  check $((rc == 0 && done_n == NRUNS)) "$label: submit + retry --failed once space returns: $done_n of $NRUNS finished (exit $rc)"
  check $(yes_if [ "$(q "$db" "select count(*) from attempts where command = 'run' and outcome in ('done','not_steady') and run_id in (select run_id from attempts where n = 1 and outcome = 'failed')")" == 0 ]) \
    "$label: the failed run resumed from its restart file, not from scratch ($(q "$db" "select group_concat(command, ',') from attempts where run_id in (select run_id from attempts where outcome = 'failed')"))"
  lost=$((lost + NRUNS - done_n))
  same_results "$db" "$root" "$label"
}
mkdir -p "$WORK/full"
if mount -t tmpfs -o size=300k tmpfs "$WORK/full" 2>/dev/null; then
  disk_case disk_full "$WORK/full" 0
else
  check 0 "disk full: cannot mount a tmpfs here (needs root)"
fi
# 40 kB: the database fits, each restart file (44 kB) does not
disk_case file_size_limit "$WORK" 40

# ---------------------------------------------------------------------------------------------
# 3. A diverging run
# ---------------------------------------------------------------------------------------------
D=$WORK/div; mkdir -p "$D"
cat >"$D/spec.yaml" <<EOF
name: div
root: $D/root
base:
  suspension: {d_over_nx: 0.125}
  numerics: {u_inf_lattice: 0.02}   # the speeds the guard of 0.015 trips at
  run: {duration: 4, sample_every: 0.1, restart_every: 1, threads: 1, progress_every: 1000}
sweep:
  numerics.speed_guard: [0.015, 0.25]
EOF
DDB=$D/root/campaign.db
(cd "$D" && camp -q submit spec.yaml --progress-every 0) >"$D/submit.out" 2>&1; rc=$?
faults=$((faults + 1))
did=$(q "$DDB" "select id from runs where state = 'diverged'")
check $((rc == 3)) "diverged: submit exits 3 (got $rc)"
check $(yes_if [ -n "$did" ] && [ "$(q "$DDB" "select count(*) from runs where state in ('done','not_steady')")" == 1 ]) \
  "diverged: one run diverged ($did), the other finished"
if [[ -n $did ]]; then
  reason=$(q "$DDB" "select reason from runs where id = '$did'")
  pstep=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['step'])" "$D/root/$did/progress.json" 2>/dev/null)
  total=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['total_steps'])" "$D/root/$did/progress.json" 2>/dev/null)
  last=$(tail -n1 "$D/root/$did/series.csv" | cut -d, -f2)
  ok=0; [[ -n $pstep && $reason == *"speed guard"*"at step $pstep" ]] && ok=1
  check $ok "diverged: DB reason has the cause and the step: '$reason'"
  # the guard is checked every step: the solver stops at the step it trips, long before the end
  ok=0; [[ -n $pstep && $pstep == "$last" && $pstep -lt $((total / 2)) ]] && ok=1
  check $ok \
    "diverged: stopped at the step the guard tripped (progress.json step $pstep, last series row step $last, of $total)"
  (cd "$D" && camp -q retry spec.yaml --failed --progress-every 0) >>"$D/retry.out" 2>&1
  n=$(q "$DDB" "select count(*) from attempts where run_id = '$did'")
  check $((n == 1)) "diverged: retry --failed does not retry it ($n attempt(s))"
  (cd "$D" && camp -q retry spec.yaml --failed --diverged --progress-every 0) >>"$D/retry.out" 2>&1; rc=$?
  n=$(q "$DDB" "select count(*) from attempts where run_id = '$did'")
  reason2=$(q "$DDB" "select reason from runs where id = '$did'")
  check $((n == 2 && rc == 3)) "diverged: retry --diverged runs it again ($n attempts, exit $rc)"
  check $(yes_if [ "$reason2" == "$reason" ]) "diverged: and it diverges at the same step again (deterministic): '$reason2'"
  [[ $reason2 == "$reason" ]] || changed=$((changed + 1))
fi

echo "wall time: $((SECONDS - T0)) s"
echo "campaign faults: $faults faults injected, $lost runs lost, $changed results changed"
[[ -n $SUMMARY ]] && echo "campaign_faults 0 $faults $lost $changed $failures" >"$SUMMARY"
((failures == 0 && lost == 0 && changed == 0))
