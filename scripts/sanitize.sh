#!/usr/bin/env bash
# Builds the whole suite with AddressSanitizer + UndefinedBehaviorSanitizer (SLURRY_SANITIZE=ON,
# g++, -O1 -g, UBSan without recovery so any finding aborts) in build-asan/ and runs ctest on it.
# Usage: scripts/sanitize.sh [extra ctest args]
#
# Excluded here (and only here; scripts/test.sh runs them):
#   label slurm  - the Slurm executor tests (another engineer's; they need a Slurm setup)
#   the three longest validation tests (~50 s each in Release, several minutes under ASan):
#   Momentum.RemedyKeepsTotalMomentumAtZero, Momentum.DriftIsThereWithoutRemedy and
#   StabilityWindow.RefusedCornerRunsInsideTheQuotedWindow. They run the same solver code as the
#   remaining validation tests (lattice, coupling, contacts, remedy), only for much longer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
T0=$SECONDS
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DSLURRY_SANITIZE=ON >/dev/null
cmake --build build-asan -j "$(nproc)"
echo "sanitize: build $((SECONDS - T0)) s" >&2
# halt_on_error/abort: a report fails the test; detect_leaks: LSan at exit (HDF5-internal noise suppressed)
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
EXCLUDE='^(Momentum\.RemedyKeepsTotalMomentumAtZero|Momentum\.DriftIsThereWithoutRemedy|StabilityWindow\.RefusedCornerRunsInsideTheQuotedWindow)$'
cd build-asan
ctest --output-on-failure -j 2 --timeout 900 -LE slurm -E "$EXCLUDE" "$@"
echo "sanitize: total $((SECONDS - T0)) s" >&2
