#!/usr/bin/env bash
# Reliability suite (issue 5): one table over every part of the suite.
#   summary.sh SUMMARY_DIR PART...
# Each part (run_catalogue.sh, disk_full.sh, campaign_faults.sh) writes SUMMARY_DIR/PART.txt:
#   PART BAD_INPUTS FAULTS LOST CHANGED CHECKS_FAILED
# This prints the table (also to SUMMARY_DIR/table.txt) and the line
#   reliability: N bad inputs tried, M faults injected, L runs lost, C results changed
# and fails if a part lost a run, changed a result or failed a check. A part that did not report
# is listed as such (ctest adds this test to any selection of one part, e.g. -R ReliabilityDiskFull).
set -u
DIR=${1:?usage: summary.sh SUMMARY_DIR PART...}; shift
tb=0 tf=0 tl=0 tc=0 tx=0
{
  printf '%-16s | %16s | %15s | %9s | %15s | %13s\n' part "bad inputs tried" "faults injected" "runs lost" "results changed" "checks failed"
  printf '%s\n' "-----------------+------------------+-----------------+-----------+-----------------+--------------"
  for p in "$@"; do
    name=""; [[ -f $DIR/$p.txt ]] && read -r name b f l c x <"$DIR/$p.txt"
    if [[ $name != "$p" ]]; then
      # not selected in this ctest run, or it died (then its own test has failed)
      printf '%-16s | %s\n' "$p" "did not report (not run in this ctest invocation, or it died)"; continue
    fi
    printf '%-16s | %16d | %15d | %9d | %15d | %13d\n' "$p" "$b" "$f" "$l" "$c" "$x"
    tb=$((tb + b)) tf=$((tf + f)) tl=$((tl + l)) tc=$((tc + c)) tx=$((tx + x))
  done
  printf '%s\n' "-----------------+------------------+-----------------+-----------+-----------------+--------------"
  printf '%-16s | %16d | %15d | %9d | %15d | %13d\n' total "$tb" "$tf" "$tl" "$tc" "$tx"
  echo "reliability: $tb bad inputs tried, $tf faults injected, $tl runs lost, $tc results changed"
} >"$DIR/table.txt"
cat "$DIR/table.txt"
((tl == 0 && tc == 0 && tx == 0))
