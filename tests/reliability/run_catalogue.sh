#!/usr/bin/env bash
# Reliability suite (issue 5): the catalogue of bad inputs plus fault injection.
#
#   run_catalogue.sh SLURRY CAMPAIGN SRCDIR [SUMMARY_FILE]
#
# 1. Every bad_inputs/*.yaml (a file, or a directory standing for "a directory given as the spec")
#    is run with `slurry run FILE --out TMP/x` and `slurry info FILE`. Its header (or the sidecar
#    FILE.expect, for entries that cannot carry a comment) says what must happen:
#      # expect: exit=N contains="substring" [info_contains="substring"]
#      # args: --set key=value ...      (optional, passed to run and info)
#      # spec: PATH                     (optional, relative to bad_inputs/: passed instead of FILE)
#      # expected: known_bug            (optional: the code does not do it yet; reported, not fatal)
#    Exit codes must match, the message must hold the substring, and a refused run must leave no
#    half-written run directory (none, or one without spec.yaml and series.csv). An accepted one
#    (exit=0) must leave a finished run directory.
# 2. Every bad_campaigns/*.yaml is given to `campaign submit FILE --dry-run` in an empty working
#    directory: exit code and substring as above, and nothing may be left in that directory.
# 3. Faults: SIGKILL of `slurry run`/`slurry resume` at varied moments (some timed to hit a restart
#    file being written), then resume until exit 0; corrupted newest restart files. Each recovered
#    run must end byte-identical to an uninterrupted reference (series.csv, `slurry series`, and every
#    physics dataset of the final restart file).
#
# Prints a table `input | expected | got | ok` and finally exactly one line
#   reliability: N bad inputs tried, M faults injected, L runs lost, C results changed
# With SUMMARY_FILE, also writes "catalogue N M L C F" there (F: checks failed) for summary.sh.
# Exits non-zero on any mismatch that is not marked known_bug, on a lost run or a changed result.
set -u
SLURRY=${1:?usage: run_catalogue.sh SLURRY CAMPAIGN SRCDIR}
CAMPAIGN=${2:?usage: run_catalogue.sh SLURRY CAMPAIGN SRCDIR}
SRC=${3:?usage: run_catalogue.sh SLURRY CAMPAIGN SRCDIR}
SUMMARY=${4:-}
SLURRY=$(readlink -f "$SLURRY"); CAMPAIGN=$(readlink -f "$CAMPAIGN"); SRC=$(readlink -f "$SRC")
export SLURRY_BIN=$SLURRY
for tool in h5dump h5ls cmp; do
  command -v "$tool" >/dev/null || { echo "reliability: $tool not found" >&2; exit 1; }
done

WORK=$(mktemp -d "${TMPDIR:-/tmp}/slurry_reliability.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
T0=$SECONDS

failures=0     # mismatches not marked known_bug
known_bugs=0   # mismatches marked known_bug
fixed=()       # entries marked known_bug that now behave as expected
tried=0        # bad inputs tried (run specs + campaign specs)
faults=0       # faults injected (SIGKILLs that hit a live process + corrupted restart files)
lost=0         # runs that could not be brought to exit 0 after a fault
changed=0      # recovered runs whose result differs from the reference
declare -a rows

row() { rows+=("$1|$2|$3|$4"); }

# header FILE KEY -> value of the "# KEY: ..." line (first one), empty if none.
header() {
  local f=$1 key=$2 line
  line=$(grep -a -m1 "^# $key:" "$f" 2>/dev/null) || return 0
  printf '%s' "${line#\# $key: }"
}
# field TEXT NAME -> the value of NAME="..." or NAME=word in TEXT.
field() {
  local text=$1 name=$2
  if [[ $text =~ (^|[[:space:]])$name=\"(([^\"\\]|\\.)*)\" ]]; then
    printf '%s' "${BASH_REMATCH[2]//\\\"/\"}"
  elif [[ $text =~ (^|[[:space:]])$name=([^[:space:]\"]+) ]]; then
    printf '%s' "${BASH_REMATCH[2]}"
  fi
}

# verdict EXPECTED_OK KNOWN_BUG NAME -> sets $ok and updates the counters.
verdict() {
  local good=$1 kb=$2 name=$3
  if [[ $good == 1 && $kb == 1 ]]; then ok="ok (known_bug fixed?)"; fixed+=("$name")
  elif [[ $good == 1 ]]; then ok="ok"
  elif [[ $kb == 1 ]]; then ok="known_bug"; known_bugs=$((known_bugs + 1))
  else ok="FAIL"; failures=$((failures + 1))
  fi
}

# ---------------------------------------------------------------------------------------------
# 1. Run-spec catalogue
# ---------------------------------------------------------------------------------------------
for entry in "$SRC"/bad_inputs/*.yaml; do
  name=$(basename "$entry")
  meta=$entry; [[ -f $entry.expect ]] && meta=$entry.expect
  expect=$(header "$meta" expect)
  if [[ -z $expect ]]; then row "$name" "(no '# expect:' header)" "-" "FAIL"; failures=$((failures + 1)); continue; fi
  want_exit=$(field "$expect" exit); want_sub=$(field "$expect" contains)
  want_info_sub=$(field "$expect" info_contains); [[ -z $want_info_sub ]] && want_info_sub=$want_sub
  kb=0; [[ $(header "$meta" expected) == known_bug* ]] && kb=1
  read -r -a args <<<"$(header "$meta" args)"
  spec=$entry; sp=$(header "$meta" spec); [[ -n $sp ]] && spec=$SRC/bad_inputs/$sp
  tried=$((tried + 1))

  out=$WORK/cat/$name/x; mkdir -p "$WORK/cat/$name"
  timeout 30 "$SLURRY" run "$spec" --out "$out" "${args[@]}" >"$WORK/cat/$name/run.out" 2>&1; run_rc=$?
  timeout 30 "$SLURRY" info "$spec" "${args[@]}" >"$WORK/cat/$name/info.out" 2>&1; info_rc=$?

  good=1; notes=()
  [[ $run_rc == "$want_exit" ]] || { good=0; notes+=("run exit"); }
  [[ $info_rc == "$want_exit" ]] || { good=0; notes+=("info exit"); }
  grep -aqF -- "$want_sub" "$WORK/cat/$name/run.out" || { good=0; notes+=("run message"); }
  grep -aqF -- "$want_info_sub" "$WORK/cat/$name/info.out" || { good=0; notes+=("info message"); }
  if [[ $want_exit == 0 ]]; then
    if [[ -f $out/spec.yaml && -f $out/series.csv ]] && grep -q '"state": "finished"' "$out/progress.json" 2>/dev/null; then dir=complete
    else dir=incomplete; good=0; notes+=("run dir"); fi
  else
    if [[ ! -e $out ]]; then dir=none
    elif [[ ! -e $out/spec.yaml && ! -e $out/series.csv ]]; then dir=empty
    else dir=half-written; good=0; notes+=("run dir"); fi
  fi
  verdict $good $kb "$name"
  got="run=$run_rc info=$info_rc dir=$dir"
  ((${#notes[@]})) && got+=" (wrong: ${notes[*]}; said: $(grep -av '^\[slurry\] *\(running\|finished\|info: time\)' "$WORK/cat/$name/run.out" | head -n1 | cut -c1-160))"
  row "$name" "exit=$want_exit \"$want_sub\"" "$got" "$ok"
done

# ---------------------------------------------------------------------------------------------
# 2. Campaign-spec catalogue
# ---------------------------------------------------------------------------------------------
for entry in "$SRC"/bad_campaigns/*.yaml; do
  name=campaign:$(basename "$entry")
  expect=$(header "$entry" expect)
  if [[ -z $expect ]]; then row "$name" "(no '# expect:' header)" "-" "FAIL"; failures=$((failures + 1)); continue; fi
  want_exit=$(field "$expect" exit); want_sub=$(field "$expect" contains)
  kb=0; [[ $(header "$entry" expected) == known_bug* ]] && kb=1
  tried=$((tried + 1))
  wd=$WORK/camp/$(basename "$entry" .yaml); mkdir -p "$wd"
  (cd "$wd" && timeout 60 "$CAMPAIGN" submit "$entry" --dry-run) >"$wd.out" 2>&1; rc=$?
  good=1; notes=()
  [[ $rc == "$want_exit" ]] || { good=0; notes+=("exit"); }
  grep -aqF -- "$want_sub" "$wd.out" || { good=0; notes+=("message"); }
  left=$(ls -A "$wd")
  if [[ $want_exit != 0 && -n $left ]]; then good=0; notes+=("left: $(echo $left)"); fi
  verdict $good $kb "$name"
  got="exit=$rc left=$([[ -n $left ]] && echo "$(echo $left)" || echo nothing)"
  ((${#notes[@]})) && got+=" (wrong: ${notes[*]}; said: $(grep -a -m1 -i 'error\|warn' "$wd.out" | cut -c1-160))"
  row "$name" "exit=$want_exit \"$want_sub\"" "$got" "$ok"
done

# ---------------------------------------------------------------------------------------------
# 3. Faults
# ---------------------------------------------------------------------------------------------
F=$WORK/fault; mkdir -p "$F"
cat >"$F/tiny.yaml" <<'EOF'
# 12x6x6 cells, 289 particles, 300 steps; a restart file every 25 steps (u_inf_lattice pinned).
suspension:
  d_over_nx: 0.083333333333333333
numerics:
  u_inf_lattice: 0.02
run:
  duration: 6
  restart_every: 0.5
  sample_every: 0.1
  threads: 1
  progress_every: 1000
EOF
FINAL=restart/restart_0000000300.h5

# physics DIR -> every dataset of the final restart file, full precision, on stdout, except the
# bookkeeping ones: cost (core/wall seconds), spec (the resolved spec text) and series_position
# (rows, bytes of series.csv); the last two are checked on their own below.
BOOKKEEPING=" cost spec series_position "
physics() {
  local f=$1/$FINAL ds=()
  [[ -f $f ]] || { echo "missing $f"; return 1; }
  local d
  for d in $(h5ls "$f" | awk '{print $1}'); do [[ $BOOKKEEPING == *" $d "* ]] || ds+=(-d "/$d"); done
  h5dump -m '%.17g' "${ds[@]}" "$f" | tail -n +2
}
# same_as_ref DIR LABEL -> 0 if DIR's results equal the reference; prints what differs.
same_as_ref() {
  local dir=$1 diff=()
  cmp -s "$dir/series.csv" "$F/ref/series.csv" || diff+=(series.csv)
  "$SLURRY" series "$dir" --csv 2>/dev/null | cmp -s - "$F/ref.series" || diff+=("slurry series")
  physics "$dir" 2>&1 | cmp -s - "$F/ref.physics" || diff+=("$FINAL")
  ((${#diff[@]} == 0)) && return 0
  echo "${diff[*]}"; return 1
}

fault_ok=1
if ! "$SLURRY" run "$F/tiny.yaml" --out "$F/ref" >"$F/ref.log" 2>&1; then
  row "fault:reference" "exit=0" "exit=$? ($(tail -n1 "$F/ref.log"))" "FAIL"; failures=$((failures + 1)); fault_ok=0
else
  "$SLURRY" series "$F/ref" --csv >"$F/ref.series" 2>/dev/null
  physics "$F/ref" >"$F/ref.physics"
fi

# kill_at DIR MODE DELAY CMD... : start CMD, SIGKILL it. MODE=time: after DELAY seconds;
# MODE=write: as soon as a restart .tmp appears in DIR/restart (a restart file being written),
# giving up after DELAY seconds. Sets $krc (exit status) and $kwhen (what the kill hit).
kill_at() {
  local dir=$1 mode=$2 delay=$3; shift 3
  "$@" >>"$dir.log" 2>&1 &
  local pid=$! t_end
  if [[ $mode == write ]]; then
    # Wait DELAY s, then kill at the first restart .tmp seen (giving up after 3 s more).
    sleep "$delay"
    t_end=$(( ${EPOCHREALTIME/./} + 3000000 ))
    while kill -0 $pid 2>/dev/null; do
      compgen -G "$dir/restart/*.tmp" >/dev/null && break
      (( ${EPOCHREALTIME/./} > t_end )) && break
    done
  else
    sleep "$delay"
  fi
  kill -9 $pid 2>/dev/null
  { wait $pid; } 2>/dev/null; krc=$?
  if [[ -f $dir/series.csv ]]; then kwhen="step $(tail -n1 "$dir/series.csv" | cut -d, -f2)"
  elif [[ -d $dir ]]; then kwhen="before spec.yaml"
  else kwhen="before the run dir"; fi
  compgen -G "$dir/restart/*.tmp" >/dev/null && kwhen+=", .tmp left: $(cd "$dir/restart" && ls *.tmp | tr "\n" " " | sed "s/ $//")"
}

# trial LABEL "MODE:DELAY ..." : kill the run (and then each resume) once per listed kill, then
# resume without interference until exit 0.
trial() {
  local label=$1 kills=$2 dir=$F/$1 n=0 hits=() k mode delay rc tmp
  for k in $kills; do
    mode=${k%%:*}; delay=${k#*:}
    if [[ -f $dir/spec.yaml ]]; then kill_at "$dir" "$mode" "$delay" "$SLURRY" resume "$dir"
    else kill_at "$dir" "$mode" "$delay" "$SLURRY" run "$F/tiny.yaml" --out "$dir"; fi
    if [[ $krc == 137 ]]; then faults=$((faults + 1)); hits+=("$kwhen"); else hits+=("not hit: exit $krc"); fi
  done
  # Recovery as the campaign manager does it: resume a run directory, start one that never got
  # its spec.yaml written.
  for n in 1 2 3; do
    if [[ -f $dir/spec.yaml ]]; then "$SLURRY" resume "$dir" >>"$dir.log" 2>&1; rc=$?
    else "$SLURRY" run "$F/tiny.yaml" --out "$dir" >>"$dir.log" 2>&1; rc=$?; fi
    [[ $rc == 0 || $rc == 2 || $rc == 4 ]] && break
  done
  local expect="killed at ${kills// /, }; recovers, identical"
  local hit; hit=$(IFS=';'; echo "${hits[*]}")
  if [[ $rc != 0 ]]; then
    lost=$((lost + 1)); row "fault:$label" "$expect" "killed: $hit; recovery exit $rc: $(tail -n1 "$dir.log" | cut -c1-120)" "FAIL"
    failures=$((failures + 1)); return
  fi
  tmp=$(compgen -G "$dir/restart/*.tmp")
  local d; d=$(same_as_ref "$dir")
  if [[ -n $d ]]; then
    changed=$((changed + 1)); row "fault:$label" "$expect" "killed: $hit; differs: $d" "FAIL"; failures=$((failures + 1))
  elif [[ -n $tmp ]]; then
    row "fault:$label" "$expect" "killed: $hit; left $tmp" "FAIL"; failures=$((failures + 1))
  else
    row "fault:$label" "$expect" "killed: $hit; identical" "ok"
  fi
}

# corrupt LABEL HOW EXPECT_MSG : copy the finished reference, damage restart files, resume.
corrupt() {
  local label=$1 how=$2 want=$3 dir=$F/$1 f sz off b
  cp -r "$F/ref" "$dir"
  f=$dir/$FINAL; sz=$(stat -c %s "$f")
  flip() {  # flip FILE OFFSET: invert one byte
    b=$(od -An -tu1 -j"$2" -N1 "$1" | tr -d ' ')
    printf "$(printf '\\%03o' $((b ^ 255)))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
  }
  case $how in
    truncate) truncate -s $((sz / 2)) "$f" ;;
    flip_middle) flip "$f" $((sz / 2)) ;;
    flip_populations)  # a byte inside the populations dataset's data
      off=$(h5dump -p -H -d /populations "$f" | awk '/OFFSET/ {print $2; exit}')
      flip "$f" $((off + 4001)) ;;
    all_three)  # every restart file damaged: resume must start from the beginning
      for g in "$dir"/restart/*.h5; do truncate -s 1000 "$g"; done ;;
  esac
  cmp -s "$f" "$F/ref/$FINAL" && { row "fault:$label" "damaged file" "damage had no effect" "FAIL"; failures=$((failures + 1)); return; }
  faults=$((faults + 1))
  "$SLURRY" resume "$dir" >"$dir.log" 2>&1; local rc=$?
  if [[ $rc != 0 ]]; then
    lost=$((lost + 1)); row "fault:$label" "falls back (\"$want\"), identical" "resume exit $rc: $(head -n1 "$dir.log" | cut -c1-120)" "FAIL"
    failures=$((failures + 1)); return
  fi
  local d said; d=$(same_as_ref "$dir"); said=$(grep -ac -- "$want" "$dir.log")
  if [[ -n $d ]]; then
    changed=$((changed + 1)); row "fault:$label" "falls back, identical" "differs: $d" "FAIL"; failures=$((failures + 1))
  elif [[ $said == 0 ]]; then
    row "fault:$label" "falls back (\"$want\"), identical" "identical, but stderr lacks the message: $(head -n1 "$dir.log" | cut -c1-120)" "FAIL"; failures=$((failures + 1))
  else
    row "fault:$label" "falls back (\"$want\"), identical" "said so; $(grep -ao 'resuming from [^ ]*\|starting the run from the beginning' "$dir.log" | head -n1); identical" "ok"
  fi
}

if ((fault_ok)); then
  # Delays: from a few ms (before spec.yaml exists) to most of the run (~0.3-0.6 s on a quiet
  # machine), with $RANDOM jitter so repeated CI runs probe different moments; "write" kills wait
  # for a restart .tmp to appear.
  j() { printf '0.%03d' $(( $1 + RANDOM % $2 )); }
  trial kill_early      "time:$(j 3 10)"
  trial kill_startup    "time:$(j 60 50)"
  trial kill_mid        "time:$(j 150 60)"
  trial kill_late       "time:$(j 250 80)"
  trial kill_in_write_1 "write:0.000"
  trial kill_in_write_2 "write:$(j 150 100)"
  trial kill_twice      "time:$(j 100 60) time:$(j 50 80)"
  trial kill_thrice     "write:$(j 90 60) time:$(j 30 50) write:$(j 60 60)"
  corrupt corrupt_truncated        truncate         "falling back to the previous one"
  corrupt corrupt_flip_middle      flip_middle      "falling back to the previous one"
  corrupt corrupt_flip_populations flip_populations "falling back to the previous one"
  corrupt corrupt_all_restarts     all_three        "no valid restart file; starting the run from the beginning"

  # Bookkeeping that a resume should leave as an uninterrupted run leaves it (no physics effect).
  nres=0; nspec=0; npos=0
  for dir in "$F"/kill_* "$F"/corrupt_*; do
    [[ -d $dir ]] || continue
    nres=$((nres + 1))
    cmp -s "$dir/spec.yaml" "$F/ref/spec.yaml" || nspec=$((nspec + 1))
    [[ $(h5dump -d /series_position "$dir/$FINAL" | tail -n +2) == $(h5dump -d /series_position "$F/ref/$FINAL" | tail -n +2) ]] || npos=$((npos + 1))
  done
  verdict $((nspec == 0)) 0 fault:spec.yaml_after_resume
  row "fault:spec.yaml_after_resume" "spec.yaml byte-identical to the reference (written once, at start)" "differs in $nspec of $nres recovered runs" "$ok"
  verdict $((npos == 0)) 0 fault:series_position_after_resume
  row "fault:series_position_after_resume" "final restart series_position = reference (rows, bytes)" "differs in $npos of $nres recovered runs" "$ok"
fi

# ---------------------------------------------------------------------------------------------
# Report
# ---------------------------------------------------------------------------------------------
w1=5; w2=8; w3=3
for r in "${rows[@]}"; do
  IFS='|' read -r a b c d <<<"$r"
  ((${#a} > w1)) && w1=${#a}; ((${#b} > w2)) && w2=${#b}; ((${#c} > w3)) && w3=${#c}
done
((w2 > 90)) && w2=90
printf "%-${w1}s | %-${w2}s | %s | %s\n" input expected got ok
printf '%s\n' "$(printf '%*s' $((w1 + w2 + 20)) '' | tr ' ' -)"
for r in "${rows[@]}"; do
  IFS='|' read -r a b c d <<<"$r"
  printf "%-${w1}s | %-${w2}s | %s | %s\n" "$a" "$b" "$c" "$d"
done
echo
((known_bugs)) && echo "known bugs (marked 'expected: known_bug', not counted as failures): $known_bugs"
((${#fixed[@]})) && echo "marked known_bug but now behaving as expected (remove the marker): ${fixed[*]}"
((failures)) && echo "FAILURES: $failures"
echo "wall time: $((SECONDS - T0)) s"
echo "reliability: $tried bad inputs tried, $faults faults injected, $lost runs lost, $changed results changed"
[[ -n $SUMMARY ]] && echo "catalogue $tried $faults $lost $changed $failures" >"$SUMMARY"
((failures == 0 && lost == 0 && changed == 0))
