#!/usr/bin/env bash
# Fault: the disk fills or a file-size limit is hit while a run writes. Expect a clear I/O error
# (exit 4, the reason named), no half-written restart file, and a run that resumes once space
# returns and ends byte-identical to an uninterrupted one.
# Usage: disk_full.sh SLURRY [SUMMARY_FILE]   (SUMMARY_FILE gets "disk_full 0 M L C F" for summary.sh)
set -uo pipefail
SLURRY=$1
SUMMARY=${2:-}
faults=0 lost=0 changed=0 nfail=0
work=$(mktemp -d)
trap 'umount "$work/small" 2>/dev/null; rm -rf "$work"' EXIT
cat > "$work/spec.yaml" <<'SPEC'
scene: periodic_settling
suspension: {d_over_nx: 0.083333333333333333}
run: {duration: 6, sample_every: 0.1, restart_every: 0.5, threads: 1, progress_every: 1000}
SPEC
fail=0
check() { if [[ $1 == 1 ]]; then echo "ok    $2"; else echo "FAIL  $2"; fail=1; nfail=$((nfail + 1)); fi; }
"$SLURRY" run "$work/spec.yaml" --out "$work/ref" 2>/dev/null || { echo "reference run failed"; exit 1; }

# 1. file-size limit: each restart file (~120 kB) exceeds 100 kB
( ulimit -f 100; "$SLURRY" run "$work/spec.yaml" --out "$work/limit" 2> "$work/limit.err" ); rc=$?
faults=$((faults + 1))
check $((rc == 4)) "ulimit -f: exit code 4 (got $rc)"
check $(grep -q "File too large" "$work/limit.err" && echo 1 || echo 0) "ulimit -f: message names the reason: $(grep -m1 'I/O error' "$work/limit.err")"
check $(ls "$work/limit/restart/"*.h5 2>/dev/null | wc -l | awk '{print ($1 == 0)}') "ulimit -f: no restart file under a final name"
"$SLURRY" resume "$work/limit" 2>/dev/null; rc=$?
((rc == 0)) || lost=$((lost + 1))
cmp -s "$work/ref/series.csv" "$work/limit/series.csv" || changed=$((changed + 1))
check $((rc == 0)) "ulimit -f: resumes once the limit is lifted (exit $rc)"
check $(cmp -s "$work/ref/series.csv" "$work/limit/series.csv" && echo 1 || echo 0) "ulimit -f: series identical to the uninterrupted run"

# 2. a full file system: a 400 kB tmpfs fills at the 4th restart file
mkdir -p "$work/small"
if mount -t tmpfs -o size=400k tmpfs "$work/small" 2>/dev/null; then
  "$SLURRY" run "$work/spec.yaml" --out "$work/small/run" 2> "$work/full.err"; rc=$?
  faults=$((faults + 1))
  check $((rc == 4)) "disk full: exit code 4 (got $rc)"
  check $(grep -q "No space left on device" "$work/full.err" && echo 1 || echo 0) "disk full: message names the reason: $(grep -m1 'I/O error' "$work/full.err")"
  mount -o remount,size=20m "$work/small"  # space returns
  "$SLURRY" resume "$work/small/run" 2> "$work/full_resume.err"; rc=$?
  ((rc == 0)) || lost=$((lost + 1))
  cmp -s "$work/ref/series.csv" "$work/small/run/series.csv" || changed=$((changed + 1))
  check $((rc == 0)) "disk full: resumes once space returns (exit $rc)"
  check $(cmp -s "$work/ref/series.csv" "$work/small/run/series.csv" && echo 1 || echo 0) "disk full: series identical to the uninterrupted run"
else
  echo "FAIL  disk full: cannot mount a tmpfs here (needs root)"; fail=1; nfail=$((nfail + 1))
fi
echo "disk full: $faults faults injected, $lost runs lost, $changed results changed"
[[ -n $SUMMARY ]] && echo "disk_full 0 $faults $lost $changed $nfail" >"$SUMMARY"
exit $fail
