#!/usr/bin/env bash
# Builds the whole suite with AddressSanitizer + UndefinedBehaviorSanitizer (SLURRY_SANITIZE=ON,
# g++, -O1 -g, UBSan without recovery so any finding aborts) in build-asan/ and runs ctest on it.
# Usage: scripts/sanitize.sh [extra ctest args]
#
# Excluded here (and only here; scripts/test.sh runs them), measured under ASan on this machine:
#   label slurm  - the Slurm suite (another engineer's; .ci/run runs it on the normal build)
#   the long physics validation runs, 15-20x slower under ASan -O1 than in Release:
#   Momentum.* (~50 s each in Release), StabilityWindow.* (~45 s), Extremes/StabilityCorner.*
#   (30-490 s each under ASan), Corners/UniformMapping.* (30-240 s each under ASan), and the
#   whole-campaign checks QuickCampaignEndsDone (~100 s in Release) and ReadmeTutorial (~50 s), whose
#   solver runs are the same code as the campaign tests that stay in. They step
#   the same lattice, coupling, contact and remedy code as the validation tests that stay in
#   (ShearWave, LatticeSources, Restart, Packing), only for many more steps.
#   The resolved validation runs Resolutions/ZickHomsy.* (10-60 s each in Release, 100-380 s under
#   ASan on CI) and ResolvedLoneSphere.* (~45 s in Release, past the 900 s timeout under ASan on CI,
#   2026-12-24): the immersed boundary's code stays covered by ResolvedConservation,
#   ResolvedCoupling.SameBytesForAnyThreadCount and ResolvedRestart, which step it with moving spheres.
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
EXCLUDE='^(TankParticles\.ExtremesRunOrAreRefused|Momentum\.|StabilityWindow\.|Extremes/StabilityCorner\.|Corners/UniformMapping\.|Resolutions/ZickHomsy\.|ResolvedLoneSphere\.|DrivenSurface\.CircularCouette|Walls\.(PoiseuilleConverges|SmagorinskyPoiseuille)|QuickCampaignEndsDone$|ReadmeTutorial$)'
cd build-asan
ctest --output-on-failure -j 2 --timeout 900 -LE slurm -E "$EXCLUDE" "$@"
echo "sanitize: total $((SECONDS - T0)) s" >&2
