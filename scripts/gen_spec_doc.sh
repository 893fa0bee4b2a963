#!/usr/bin/env bash
# Writes docs/spec.md, the run-spec reference, from `slurry keys` (which prints schemas/run_spec.yaml,
# compiled into the solver). Usage: scripts/gen_spec_doc.sh [SLURRY] [--check]
#   SLURRY   the solver (default build/solver/slurry)
#   --check  write nothing; exit 1 if the committed docs/spec.md differs from what it would write
set -euo pipefail
cd "$(dirname "$0")/.."
slurry=build/solver/slurry check=0
for a in "$@"; do
  case "$a" in
    --check) check=1 ;;
    *) slurry=$a ;;
  esac
done
[ -x "$slurry" ] || { echo "gen_spec_doc: no solver at '$slurry' (build it: bash scripts/build.sh)" >&2; exit 1; }
generated=$(
  cat <<'HEAD'
# Run-spec reference

Every key a run spec (`campaigns/specs/*.yaml`, or the `base:` of a campaign spec) may hold: its type,
default, allowed range, unit and meaning. Nested maps and dotted keys are the same
(`numerics: {d_over_dx: 1.0}` is `numerics.d_over_dx: 1.0`); `--set key.path=value` on the command line
overrides a key. A value outside its range is refused before anything runs, with a message naming the
key, the value and the allowed range.

Generated from [`schemas/run_spec.yaml`](../schemas/run_spec.yaml) by `bash scripts/gen_spec_doc.sh`
(it prints `slurry keys`); the test `SpecDocIsCurrent` fails when this page and the schema differ.
Do not edit by hand.

HEAD
  "$slurry" keys
)
if [ "$check" = 1 ]; then
  if ! diff -u docs/spec.md <(printf '%s\n' "$generated") >&2; then
    echo "gen_spec_doc: docs/spec.md is stale: run bash scripts/gen_spec_doc.sh and commit it" >&2
    exit 1
  fi
  exit 0
fi
printf '%s\n' "$generated" > docs/spec.md
echo "wrote docs/spec.md" >&2
