#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (see fuzz/README.md).
#   fuzz.sh [--time S] [--merge] [--junit FILE] [TARGET...]
#     --time S      seconds of fuzzing per target (default 60); the seeds' replay counts in it
#     --merge       afterwards, merge the inputs that add coverage into fuzz/corpus/<target>/
#                   (libFuzzer -merge=1: a minimal set; the committed corpus grows only then)
#     --junit FILE  also write a JUnit file, one test case per target (failure: the crash)
#     TARGET        e.g. world or fuzz_world (default: every fuzz/fuzz_*.cpp)
# Builds fuzz/build (clang++-14, ASan + UBSan + libFuzzer) when needed. Each target fuzzes a
# scratch copy of its committed corpus plus the shipped config files it reads (fuzz/build/run/),
# with a dictionary of the seeds' YAML keys. Crashes, leaks, UB, timeouts and out-of-memory
# inputs go to fuzz/artifacts/<target>/ (git-ignored). Exits 1 on any finding, 2 on usage or build
# errors.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
FUZZ=$ROOT/fuzz
BUILD=$FUZZ/build
RUN=$BUILD/run
ARTIFACTS=$FUZZ/artifacts
CXX=${FUZZ_CXX:-clang++-14}
TIMEOUT=${FUZZ_TIMEOUT:-25}  # [s] one input slower than this is a finding (a hang)
JOBS=${JOBS:-2}

time_per_target=60; merge=0; junit=""; targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --time) time_per_target="${2:-}"; shift ;;
    --merge) merge=1 ;;
    --junit) junit="${2:-}"; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("${1#fuzz_}") ;;
  esac
  shift
done
if ! [[ "$time_per_target" =~ ^[0-9]+$ ]] || [ "$time_per_target" -lt 1 ]; then
  echo "fuzz.sh: --time needs a whole number of seconds >= 1" >&2; exit 2
fi
if [ -n "$junit" ] && [[ "$junit" != /* ]]; then junit=$ROOT/$junit; fi
all=()
for f in "$FUZZ"/fuzz_*.cpp; do n=$(basename "$f" .cpp); all+=("${n#fuzz_}"); done
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  if [ ! -f "$FUZZ/fuzz_$t.cpp" ]; then
    echo "fuzz.sh: no target '$t' (known: ${all[*]})" >&2; exit 2
  fi
done

xml() { tr -cd '\11\12\15\40-\176' | sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g'; }

# JUnit: one case per target, from what the run collects in these arrays
r_name=(); r_secs=(); r_summary=(); r_failure=()
add_row() { r_name+=("$1"); r_secs+=("$2"); r_summary+=("$3"); r_failure+=("$4"); }
write_junit() {
  [ -z "$junit" ] && return 0
  mkdir -p "$(dirname "$junit")"
  local failures=0 i
  for i in "${!r_name[@]}"; do [ -n "${r_failure[$i]}" ] && failures=$((failures + 1)); done
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"fuzz\" tests=\"${#r_name[@]}\" failures=\"$failures\">"
    for i in "${!r_name[@]}"; do
      echo -n "  <testcase classname=\"fuzz\" name=\"fuzz_${r_name[$i]}\" time=\"${r_secs[$i]}\">"
      if [ -n "${r_failure[$i]}" ]; then
        echo -n "<failure message=\"$(head -n 1 <<<"${r_failure[$i]}" | xml)\">"
        echo -n "$(xml <<<"${r_failure[$i]}")</failure>"
      fi
      echo "<system-out>$(xml <<<"${r_summary[$i]}")</system-out></testcase>"
    done
    echo "</testsuite>"
  } > "$junit"
}

# --- build -------------------------------------------------------------------------------------
mkdir -p "$BUILD"
build_log=$BUILD/build.log
if { [ -f "$BUILD/CMakeCache.txt" ] || cmake -S "$FUZZ" -B "$BUILD" -DCMAKE_CXX_COMPILER="$CXX"; } > "$build_log" 2>&1 &&
   cmake --build "$BUILD" -j"$JOBS" >> "$build_log" 2>&1; then
  :
else
  echo "[fuzz] build failed (see $build_log):"; tail -n 20 "$build_log"
  msg="fuzz build failed (see fuzz/build/build.log)"$'\n'"$(grep -m 5 -E 'error|Error' "$build_log")"
  for t in "${targets[@]}"; do add_row "$t" 0 "build failed" "$msg"; done
  write_junit
  exit 2
fi

# --- seeds: the committed corpus plus the shipped files each loader reads -----------------------
# (the test fixtures too, when present: they are valid variants or documented refusals)
TESTS=catkin_ws/src
seed_configs() {  # target workdir: copies the files, prefixed with the selector byte if any
  local t=$1 w=$2 f
  shopt -s nullglob
  case "$t" in
    vehicle_config)
      for f in config/vehicles/*.yaml $TESTS/auriga_bringup/test/bad_vehicle.yaml; do
        cp "$f" "$w/cfg_$(basename "$f")"
      done ;;
    world)
      for f in config/worlds/*.yaml $TESTS/auriga_bringup/test/bad_world.yaml; do
        cp "$f" "$w/cfg_$(basename "$f")"
      done ;;
    sim_params)
      for f in config/sim/*.yaml $TESTS/auriga_bringup/test/{sim_ideal_hitch,record_full_rate}.yaml \
               $TESTS/auriga_bringup/test/faults/*.yaml; do
        cp "$f" "$w/cfg_$(basename "$f")"
      done ;;
    laser_odom_params) cp config/laser_odom.yaml "$w/cfg_laser_odom.yaml" ;;
    adas_params)
      { printf a; cat config/adas/adas.yaml; } > "$w/cfg_adas.yaml"
      for f in $TESTS/auriga_bringup/test/bad_adas.yaml; do { printf a; cat "$f"; } > "$w/cfg_bad_adas.yaml"; done
      { printf d; cat config/adas/dashboard.yaml; } > "$w/cfg_dashboard.yaml"
      { printf k; cat config/adas/keyboard.yaml; } > "$w/cfg_keyboard.yaml"
      { printf W; cat config/adas/wheel.yaml; } > "$w/cfg_wheel.yaml"
      { printf R; cat config/adas/driver.yaml; } > "$w/cfg_driver.yaml"
      for f in config/adas/devices/*.yaml; do { printf e; cat "$f"; } > "$w/cfg_dev_$(basename "$f")"; done ;;
  esac
  shopt -u nullglob
}

make_dict() {  # workdir dict: the YAML keys of the seeds and a few YAML tokens
  local w=$1 d=$2
  {
    grep -h -o -E '^[[:space:]-]*[A-Za-z_][A-Za-z0-9_]*:' "$w"/* 2>/dev/null |
      sed -E 's/^[[:space:]-]*//' | sort -u | sed -E 's/^(.*)$/"\1"/'
    printf '"%s"\n' ".inf" "-.inf" ".nan" "~" "null" "true" "false" "[]" "{}" "- " ": " \
      "1e308" "-1e308" "4.9e-324" "0x7fffffff" "&a" "*a" "!!str" "? "
  } > "$d"
}

# --- run ---------------------------------------------------------------------------------------
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
rm -rf "$RUN"
mkdir -p "$RUN"
printf -v table '%-18s %10s %7s %6s %7s %11s %5s  %s\n' target execs exec/s cov ft corpus new findings
any_finding=0
classify() {  # a short name of the first finding in a libFuzzer log
  local line
  line=$(grep -m 1 -E '==FUZZ FINDING==|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|terminate called' "$1")
  case "$line" in
    *"==FUZZ FINDING=="*) echo "property: ${line#*==FUZZ FINDING== }" | cut -c1-120 ;;
    *"runtime error:"*) echo "UB: ${line#*runtime error: }" | cut -c1-120 ;;
    *LeakSanitizer*) echo "memory leak" ;;
    *AddressSanitizer*) echo "ASan: $(sed -E 's/.*AddressSanitizer: ([A-Za-z-]+).*/\1/' <<<"$line")" ;;
    *"terminate called"*) echo "uncaught exception: ${line#*terminate called }" | cut -c1-120 ;;
    *libFuzzer*) echo "$(sed -E 's/.*ERROR: libFuzzer: //' <<<"$line")" | cut -c1-60 ;;
  esac
}
final_stat() { grep -m 1 "^stat::$1:" "$log" | awk '{print $2}'; }
for t in "${targets[@]}"; do
  bin=$BUILD/fuzz_$t
  work=$RUN/$t/corpus
  art=$ARTIFACTS/$t
  log=$RUN/$t/fuzz.log
  mkdir -p "$work" "$art"
  [ -d "$FUZZ/corpus/$t" ] && cp "$FUZZ/corpus/$t"/* "$work"/ 2>/dev/null
  seed_configs "$t" "$work"
  dict_opt=()
  if [ "$t" != setpoint ] && [ "$t" != limits ]; then  # binary inputs: no YAML dictionary
    make_dict "$work" "$RUN/$t/yaml.dict"
    dict_opt=(-dict="$RUN/$t/yaml.dict")
  fi
  seeds=$(ls "$work" | wc -l)
  before=$(ls "$art" | wc -l)
  echo "[fuzz] $t: ${time_per_target} s from $seeds seeds (log: ${log#$ROOT/})"
  start=$(date +%s)
  "$bin" -max_total_time="$time_per_target" -timeout="$TIMEOUT" -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$art/" "${dict_opt[@]}" "$work" > "$log" 2>&1
  rc=$?
  secs=$(( $(date +%s) - start ))
  execs=$(final_stat number_of_executed_units); eps=$(final_stat average_exec_per_sec)
  new=$(final_stat new_units_added)
  last=$(grep -E '^#[0-9]+[[:space:]]+(DONE|NEW|REDUCE|pulse|INITED)' "$log" | tail -n 1)
  cov=$(grep -o -E 'cov: [0-9]+' <<<"$last" | awk '{print $2}')
  ft=$(grep -o -E 'ft: [0-9]+' <<<"$last" | awk '{print $2}')
  corp=$(grep -o -E 'corp: [0-9]+/[0-9]+[a-zA-Z]*' <<<"$last" | awk '{print $2}')
  mapfile -t written < <(grep -o -E 'Test unit written to .*' "$log" | sed 's/Test unit written to //')
  after=$(ls "$art" | wc -l)
  failure=""
  if [ $rc -ne 0 ] || [ ${#written[@]} -gt 0 ] || [ "$after" -gt "$before" ]; then
    any_finding=1
    # The report's first lines: from the first sanitizer/finding line on.
    report=$(grep -n -m 1 -E '==FUZZ FINDING==|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error:|terminate called|deadly signal|out-of-memory' "$log" | cut -d: -f1)
    first=$(if [ -n "$report" ]; then sed -n "${report},$((report + 14))p" "$log"; else tail -n 15 "$log"; fi)
    kind=$(classify "$log")
    unit=${written[0]:-"(no artifact: libFuzzer exited $rc)"}
    finding="${kind:-exit $rc} -> ${unit#$ROOT/}"
    failure="fuzz_$t: ${kind:-libFuzzer exited $rc}; reproducer ${unit#$ROOT/} (run: fuzz/build/fuzz_$t ${unit#$ROOT/})"$'\n'"$first"
  else
    finding=none
  fi
  row=$(printf '%-18s %10s %7s %6s %7s %11s %5s  %s' "$t" "${execs:--}" "${eps:--}" "${cov:--}" \
    "${ft:--}" "${corp:--}" "${new:--}" "$finding")
  echo "$row"
  [ "$finding" != none ] && printf '%s\n' "$first" | sed 's/^/    /'
  table+="$row"$'\n'
  summary="execs ${execs:--}, exec/s ${eps:--}, cov ${cov:--}, ft ${ft:--}, corpus ${corp:--}, new ${new:--}, ${secs} s, findings: $finding"
  add_row "$t" "$secs" "$summary" "$failure"
  if [ $merge -eq 1 ]; then
    mkdir -p "$FUZZ/corpus/$t"
    n0=$(ls "$FUZZ/corpus/$t" | wc -l)
    "$bin" -merge=1 -timeout="$TIMEOUT" -artifact_prefix="$art/" "$FUZZ/corpus/$t" "$work" \
      > "$RUN/$t/merge.log" 2>&1 || echo "[fuzz] $t: merge failed (see ${RUN#$ROOT/}/$t/merge.log)"
    echo "[fuzz] $t: merged $(( $(ls "$FUZZ/corpus/$t" | wc -l) - n0 )) new inputs into fuzz/corpus/$t"
  fi
done

echo
echo "[fuzz] ${time_per_target} s per target"
printf '%s' "$table"
write_junit
if [ $any_finding -ne 0 ]; then
  echo "[fuzz] FINDINGS: reproducers in fuzz/artifacts/ (see fuzz/README.md: adding a reproducer)"
  exit 1
fi
echo "[fuzz] no findings"
