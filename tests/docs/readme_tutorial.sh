#!/usr/bin/env bash
# Runs every ```bash tutorial block of README.md, in order, as one shell session, and fails if any
# command exits non-zero. Usage: readme_tutorial.sh SOURCE_DIR BUILD_DIR
# It works in a scratch directory holding a copy of campaigns/ and links to BUILD_DIR's solver/
# and pipeline/, so the README's relative paths (campaigns/..., runs/..., build/...) resolve. The
# campaigns are made small: every `duration:` in the specs becomes 2 d/u_inf, each
# `--set run.duration=N` N/10, and `timeout -s INT N` 3 s, so the whole tutorial takes about a minute.
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build"
ln -s "$(cd "$build" && pwd)/solver" "$work/build/solver"
ln -s "$(cd "$build" && pwd)/pipeline" "$work/build/pipeline"
cp -r "$src/campaigns" "$work/"
sed -i -E 's/duration: *[0-9.]+/duration: 2.0/' "$work"/campaigns/*.yaml "$work"/campaigns/specs/*.yaml
# The blocks, in order: lines between "```bash tutorial" and the closing "```".
awk '/^```bash tutorial *$/ {on = 1; next} /^```/ {on = 0} on' "$src/README.md" > "$work/tutorial.sh"
n=$(grep -cve '^\s*$' "$work/tutorial.sh" || true)
[ "$n" -ge 10 ] || { echo "readme_tutorial: only $n commands found in README.md's tutorial blocks" >&2; exit 1; }
perl -pi -e 's/run\.duration=(\d+)/"run.duration=".($1 \/ 10)/ge; s/timeout -s INT \d+/timeout -s INT 3/g' "$work/tutorial.sh"
echo "readme_tutorial: $n commands" >&2
cd "$work"
# -e: the first command that exits non-zero fails the test (pipefail off: `| head` may cut a writer short).
bash -e -x "$work/tutorial.sh" > "$work/out.txt" 2> "$work/err.txt" || {
  echo "readme_tutorial: a command failed; the last lines:" >&2
  tail -n 30 "$work/err.txt" >&2
  exit 1
}
echo "readme_tutorial: every command exited 0" >&2
