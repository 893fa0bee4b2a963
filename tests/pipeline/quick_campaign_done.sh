#!/usr/bin/env bash
# The README's main job ends clean: campaigns/quick.yaml, as scripts/quickstart.sh submits it (real
# solver, --jobs 2), ends with every run `done` by the manager's own statistics (not `not_steady`,
# not failed), and `campaign results quick` fits 160 columns. Usage: quick_campaign_done.sh SOURCE_DIR SLURRY CAMPAIGN
set -euo pipefail
src=$1 slurry=$2 campaign=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$campaign" --solver "$slurry" submit "$src/campaigns/quick.yaml" --jobs 2 --progress-every 0 2> submit.err || {
  echo "quick campaign: submit exited $?"; tail -n 20 submit.err; exit 1; }
"$campaign" results quick --format csv > results.csv
"$campaign" results quick > results.txt
cat results.txt
states=$(tail -n +2 results.csv | cut -d, -f2 | sort | uniq -c | tr -s ' ')
echo "states:$states"
[ "$(tail -n +2 results.csv | wc -l)" -eq 2 ] || { echo "quick campaign: expected 2 runs"; exit 1; }
if tail -n +2 results.csv | cut -d, -f2 | grep -vqx done; then
  echo "quick campaign: not every run is done"; grep -E "not_steady|extending|failed" submit.err || true; exit 1
fi
width=$(awk '{ n = length($0); if (n > w) w = n } END { print w }' results.txt)   # gawk/mawk in a UTF-8 locale count characters
[ "$width" -le 160 ] || { echo "quick campaign: results table is $width columns wide"; exit 1; }
grep -q "^campaign quick: 2 run(s) in .*: 2 done, 0 not steady, 0 failed" submit.err || {
  echo "quick campaign: no end summary"; tail -n 5 submit.err; exit 1; }
