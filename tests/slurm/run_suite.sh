#!/usr/bin/env bash
# Slurm suite (issue 6): starts a real single-node Slurm (scripts/slurm_single_node.sh: slurmctld,
# slurmd and munged on this machine, no accounting database), then
#   1. submits the quick campaign (tests/slurm/quick_slurm.yaml: campaigns/quick.yaml with its
#      uniform-mapping run made long) with --executor slurm, --time 1 and -j 2 and returns at once;
#   2. kills the solver of the lambda/d = 1.5 run with SIGKILL after its first restart file:
#      `campaign status` must record it as interrupted (killed by signal 9);
#   3. submits two long runs of a second campaign as two job arrays (--max-array-size 1) and
#      cancels them with `campaign cancel` (scancel); once Slurm has forgotten the jobs
#      (MinJobAge), `campaign status` must still learn their end from the jobcomp file;
#   4. `campaign resume quick --time 10 --wait`: the killed run is resumed from its restart file with
#      a new job, and the long run, whose 1-minute job got SIGTERM before its time limit, is resumed
#      too; both must finish, each with a `resume` attempt that started at a restart step > 0;
#   5. packs two short runs into one array task (--pack) and checks both finish in that one task;
# prints `campaign status quick`, and stops Slurm on exit. Fails (does not skip) if Slurm cannot start.
#
# Usage: run_suite.sh SLURRY CAMPAIGN [SOURCE_DIR]     (needs root: it starts the daemons)
set -euo pipefail
SLURRY=$(readlink -f "$1")
CAMPAIGN=$(readlink -f "$2")
SRC=$(cd "${3:-$(dirname "$0")/../..}" && pwd)
T0=$(date +%s)
export SLURM_BASE=${SLURM_BASE:-/tmp/slurry-slurm}
export SLURM_MIN_JOB_AGE=2   # finished jobs leave slurmctld's memory soon: the jobcomp file must be used
export SLURM_KILL_WAIT=20
WORK=$(mktemp -d /tmp/slurry-slurm-suite-XXXXXX)
export SLURRY_BIN=$SLURRY
say() { echo "[slurm-suite +$(( $(date +%s) - T0 ))s] $*"; }
fail() {
  echo "[slurm-suite] FAIL: $*" >&2
  "$CAMPAIGN" --runs-dir "$WORK/runs" status quick >&2 2>&1 || true
  exit 1
}
cleanup() {
  local rc=$?
  set +e
  if command -v scancel >/dev/null && [ -n "${SLURM_CONF:-}" ]; then
    for n in quick slurm_cancel slurm_pack; do scancel --name="slurry:$n" 2>/dev/null; done
  fi
  bash "$SRC/scripts/slurm_single_node.sh" stop
  if [ $rc = 0 ]; then rm -rf "$WORK"; else echo "[slurm-suite] kept $WORK and $SLURM_BASE/log for inspection" >&2; fi
  say "wall time $(( $(date +%s) - T0 )) s, exit $rc"
  exit $rc
}
trap cleanup EXIT
trap 'exit 143' TERM INT
# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s
wait_for() {
  local t=$1 what=$2 i
  shift 2
  for ((i = 0; i < t * 2; i++)); do
    if "$@"; then return 0; fi
    sleep 0.5
  done
  fail "timed out after ${t} s waiting for: $what"
}

bash "$SRC/scripts/slurm_single_node.sh" start || fail "Slurm did not start (see the messages above)"
# shellcheck disable=SC1091
source "$SLURM_BASE/env"
command -v sqlite3 >/dev/null || fail "sqlite3 (the command-line client) is needed by this suite"
cd "$WORK"
C() { "$CAMPAIGN" --runs-dir "$WORK/runs" "$@"; }
DB=$WORK/runs/quick/campaign.db
q() { sqlite3 -batch -noheader "$1" "$2"; }

# ---- 1. submit: returns once the array is submitted -------------------------------------------------
say "submit quick through Slurm"
C submit "$SRC/tests/slurm/quick_slurm.yaml" --executor slurm --partition debug --time 1 --signal-lead 10 \
  --cpus-per-run 1 -j 2 --pack 0 --poll-every 2 --progress-every 0 || fail "submit --executor slurm exited $?"
A=$(q "$DB" "SELECT id FROM runs WHERE params LIKE '%\"1.5\"%'")
B=$(q "$DB" "SELECT id FROM runs WHERE params LIKE '%\"inf\"%'")
[ -n "$A" ] && [ -n "$B" ] || fail "runs not recorded (A='$A' B='$B')"
JA=$(q "$DB" "SELECT job_id FROM runs WHERE id='$A'")
JB=$(q "$DB" "SELECT job_id FROM runs WHERE id='$B'")
[[ $JA =~ ^[0-9]+_[0-9]+$ && $JB =~ ^[0-9]+_[0-9]+$ ]] || fail "no Slurm job ids recorded (A: '$JA', B: '$JB')"
[ "${JA%_*}" = "${JB%_*}" ] || fail "the two runs should be tasks of one array ($JA, $JB)"
scontrol -o show job "${JA%_*}" | grep -q 'ArrayTaskThrottle=2' || fail "-j 2 did not become the array throttle %2"
scontrol -o show job "${JA%_*}" | grep -q 'JobName=slurry:quick' || fail "job name is not slurry:quick"
squeue -h -r --name=slurry:quick -o '%i %T' | grep -q "$JA" || fail "job $JA not in squeue"
say "runs A=$A (job $JA), B=$B (job $JB)"
C status quick > status1.txt || true
grep -q "$JA" status1.txt || fail "campaign status does not show job $JA: $(cat status1.txt)"

# ---- 2. kill A's solver after its first restart file ------------------------------------------------
DA=$WORK/runs/quick/$A
wait_for 120 "run A's first restart file" bash -c "ls '$DA'/restart/restart_*.h5 >/dev/null 2>&1"
PID=$(pgrep -f -- "--out $DA" | head -1 || true)
[ -n "$PID" ] || fail "no solver process for run A"
kill -KILL "$PID"
say "killed run A's solver (pid $PID) with SIGKILL"
wait_for 60 "campaign status to record run A as interrupted" bash -c \
  "'$CAMPAIGN' --runs-dir '$WORK/runs' status quick >/dev/null 2>&1; [ \"\$(sqlite3 '$DB' \"SELECT state FROM runs WHERE id='$A'\")\" = interrupted ]"
RA=$(q "$DB" "SELECT reason FROM runs WHERE id='$A'")
[[ $RA == *"signal 9"* && $RA == *"$JA"* ]] || fail "run A's reason should name signal 9 and job $JA: '$RA'"
say "run A interrupted: $RA"

# ---- 3. cancel: two arrays (--max-array-size 1), scancel, end learned from the jobcomp file -------------
sed -e 's/duration: 3.0/duration: 400.0/' -e 's/^name: slurm_small/name: slurm_cancel/' "$SRC/tests/slurm/small.yaml" > cancel.yaml
C submit cancel.yaml --executor slurm --time 5 --max-array-size 1 --pack 0 --poll-every 2 --progress-every 0 \
  || fail "submit of the cancel campaign exited $?"
CDB=$WORK/runs/slurm_cancel/campaign.db
[ "$(q "$CDB" "SELECT count(DISTINCT substr(job_id, 1, instr(job_id, '_') - 1)) FROM runs")" = 2 ] \
  || fail "--max-array-size 1 should give two job arrays: $(q "$CDB" "SELECT job_id FROM runs")"
CJOBS=$(q "$CDB" "SELECT job_id FROM runs" | tr '\n' ' ')
# cancel once a solver is past its start-up (a restart file written: its SIGTERM handler is in place)
wait_for 120 "a run of the cancel campaign to write a restart file" bash -c "ls '$WORK'/runs/slurm_cancel/*/restart/restart_*.h5 >/dev/null 2>&1"
C cancel slurm_cancel || fail "campaign cancel exited $?"
wait_for 60 "the cancelled jobs to leave squeue" bash -c "[ -z \"\$(squeue -h -r --name=slurry:slurm_cancel)\" ]"
say "cancelled jobs $CJOBS; waiting until slurmctld forgets them (MinJobAge)"
forgotten() { local j; for j in $CJOBS; do scontrol -o show job "${j%_*}" >/dev/null 2>&1 && return 1; done; return 0; }
wait_for 150 "slurmctld to purge the cancelled jobs" forgotten
C status slurm_cancel > status_cancel.txt && fail "status of a cancelled campaign should exit 3"
[ "$(q "$CDB" "SELECT count(*) FROM runs WHERE state='cancelled' AND job_state='CANCELLED'")" = 2 ] \
  || fail "both runs should be cancelled with Slurm state CANCELLED (from the jobcomp file): $(q "$CDB" "SELECT state, job_state, reason FROM runs")"
[ "$(q "$CDB" "SELECT count(*) FROM attempts WHERE end_time IS NOT NULL")" = 2 ] || fail "cancelled attempts not closed"
# the one that ran got SIGTERM from scancel, wrote a restart file and exited 5
[ "$(q "$CDB" "SELECT count(*) FROM attempts WHERE exit_code=5")" = 1 ] || fail "the running cancelled run should have exited 5: $(q "$CDB" "SELECT job_id, exit_code, reason FROM attempts")"
JR=$(q "$CDB" "SELECT job_id FROM attempts WHERE exit_code=5")
grep -q "JobState=CANCELLED .*ArrayJobId=${JR%_*} ArrayTaskId=0 " "$SLURM_BASE/log/jobcomp.txt" || fail "no CANCELLED jobcomp record of job $JR"
say "cancel campaign: both runs cancelled, recorded from the jobcomp file"

# ---- 4. resume: A from its restart file with a new job; B after its time limit -------------------------
say "resume quick --time 10 --wait"  # the long run's remaining ~100000 steps: ~1 min, 10 on a slow day
C resume quick --time 10 --wait --progress-every 10 || fail "resume --wait exited $?"
for r in "$A" "$B"; do  # not_steady: finished, but too short for 20 effective samples (quick's 1.5 run)
  [[ "$(q "$DB" "SELECT state FROM runs WHERE id='$r'")" =~ ^(done|not_steady)$ ]] || fail "run $r not done: $(q "$DB" "SELECT state, reason FROM runs WHERE id='$r'")"
done
# A: killed, then resumed by a new job from a restart file at step > 0
[ "$(q "$DB" "SELECT outcome FROM attempts WHERE run_id='$A' AND n=1")" = interrupted ] || fail "A's first attempt not interrupted"
[ "$(q "$DB" "SELECT command FROM attempts WHERE run_id='$A' AND n=2")" = resume ] || fail "A's second attempt is not a resume"
JA2=$(q "$DB" "SELECT job_id FROM attempts WHERE run_id='$A' AND n=2")
[ -n "$JA2" ] && [ "$JA2" != "$JA" ] || fail "A was not resumed by a new job ($JA -> '$JA2')"
STEP_A=$(grep -o 'resuming from restart_[0-9]*\.h5 at step [0-9]*' "$DA/stderr.log" | head -1 | awk '{print $NF}')
[ -n "$STEP_A" ] && [ "$STEP_A" -gt 0 ] || fail "A's stderr.log shows no resume from a restart step > 0"
# B: its first job got SIGTERM before the time limit (restart written, exit 5), then it resumed
RB1=$(q "$DB" "SELECT reason FROM attempts WHERE run_id='$B' AND n=1")
[ "$(q "$DB" "SELECT outcome FROM attempts WHERE run_id='$B' AND n=1")" = interrupted ] || fail "B's first attempt not interrupted: $RB1"
[[ $RB1 == *"time limit"* ]] || fail "B's first attempt should have ended at its time limit: '$RB1'"
[ "$(q "$DB" "SELECT count(*) FROM attempts WHERE run_id='$B' AND command='resume'")" -ge 1 ] || fail "B was never resumed"
STEP_B=$(grep -o 'resuming from restart_[0-9]*\.h5 at step [0-9]*' "$WORK/runs/quick/$B/stderr.log" | head -1 | awk '{print $NF}')
[ -n "$STEP_B" ] && [ "$STEP_B" -gt 0 ] || fail "B's stderr.log shows no resume from a restart step > 0"
[ "$(q "$DB" "SELECT count(DISTINCT job_id) FROM attempts WHERE run_id='$B'")" -ge 2 ] || fail "B was not resumed by a new job"
# the results are complete: statistics for both runs
[ "$(q "$DB" "SELECT count(DISTINCT run_id) FROM statistics WHERE observable='us'")" = 2 ] || fail "statistics missing"
say "A resumed at step $STEP_A by job $JA2; B interrupted at its time limit ($RB1), resumed at step $STEP_B"

# ---- 5. packing: two short runs in one array task -----------------------------------------------------
sed -e 's/^name: slurm_small/name: slurm_pack/' "$SRC/tests/slurm/small.yaml" > pack.yaml
C submit pack.yaml --executor slurm --time 5 --pack 600 --wait --poll-every 1 --progress-every 0 || fail "packed submit exited $?"
PDB=$WORK/runs/slurm_pack/campaign.db
[ "$(q "$PDB" "SELECT count(*) FROM runs WHERE state IN ('done','not_steady')")" = 2 ] || fail "packed runs not done: $(q "$PDB" "SELECT state, reason FROM runs")"
[ "$(q "$PDB" "SELECT count(DISTINCT job_id) FROM runs")" = 1 ] || fail "--pack 600 should put both runs in one task: $(q "$PDB" "SELECT job_id FROM runs")"
say "packed: both runs done in task $(q "$PDB" "SELECT DISTINCT job_id FROM runs")"

echo "---- campaign status quick (through Slurm) ----"
C status quick || fail "status quick should exit 0 when every run is done"
echo "---- attempts ----"
sqlite3 -header -column "$DB" "SELECT substr(run_id,1,8) AS run, n, command, job_id, exit_code, outcome, substr(reason,1,110) AS reason FROM attempts ORDER BY run_id, n"
say "PASS"
