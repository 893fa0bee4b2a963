#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/, clang-14, ASan + UBSan) in build-fuzz/ and runs each
# for a bounded time from its seed corpus (tests/fuzz/corpus/<target>/). Fails if a target finds a
# crash, a leak, a sanitizer report, a timeout or an out-of-memory, and prints the reproducer.
# Usage: scripts/fuzz.sh [seconds per target, default 60]
# Reproduce a finding: build-fuzz/tests/fuzz/fuzz_<target> <reproducer file>
set -euo pipefail
cd "$(dirname "$0")/.."
SECS=${1:-${FUZZ_SECONDS:-60}}
bash scripts/setup.sh
T0=$SECONDS
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
      -DCMAKE_CXX_COMPILER=clang++-14 -DSLURRY_FUZZ=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_spec fuzz_restart
OUT=build-fuzz/fuzz-out
mkdir -p "$OUT"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# the restart target writes each input to a temporary file: keep that in memory where possible
[[ -d /dev/shm && -w /dev/shm ]] && export TMPDIR=/dev/shm
fail=0
for t in spec restart; do
  # New inputs go to a scratch corpus (the seed corpus in tests/ stays as committed); the seeds
  # are read from tests/fuzz/corpus/$t. Reproducers land in $OUT/$t/.
  work=$OUT/$t; rm -rf "$work"; mkdir -p "$work/corpus" "$work/artifacts"
  extra=()
  # fuzz_restart: HDF5 keeps free lists, so nearly every input ends with unfreed blocks and libFuzzer
  # would run a full leak scan after each (30 instead of ~190 inputs/s). Leaks in our reader are
  # checked by LSan in the sanitizer build (unit_h5archive, FuzzReplay.restart) instead.
  [[ $t == restart ]] && extra=(-detect_leaks=0)
  echo "fuzz: $t for $SECS s (seeds: $(ls tests/fuzz/corpus/$t | wc -l) files, $(du -sb tests/fuzz/corpus/$t | cut -f1) bytes)"
  set +e
  "build-fuzz/tests/fuzz/fuzz_$t" "$work/corpus" "tests/fuzz/corpus/$t" "${extra[@]}" \
      -max_total_time="$SECS" -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/" >"$work/log" 2>&1
  rc=$?
  set -e
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$work/log" | sed "s/^/fuzz: $t /" || true
  echo "fuzz: $t corpus now $(ls "$work/corpus" | wc -l) new inputs; $(grep -a -o 'cov: [0-9]*' "$work/log" | tail -n1)"
  repro=$(ls "$work/artifacts" 2>/dev/null || true)
  if [[ $rc != 0 || -n $repro ]]; then
    fail=1
    echo "fuzz: $t FOUND A PROBLEM (exit $rc). Log tail:"
    grep -a -v '^#[0-9]' "$work/log" | tail -n 40
    for r in $repro; do echo "fuzz: $t reproducer: $work/artifacts/$r  (run: build-fuzz/tests/fuzz/fuzz_$t $work/artifacts/$r)"; done
  else
    echo "fuzz: $t ok, no finding"
  fi
done
echo "fuzz: total $((SECONDS - T0)) s"
exit $fail
