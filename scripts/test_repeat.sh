#!/usr/bin/env bash
# Runs `make test` N times, each from a fresh clone of the committed HEAD, and prints a table of
# the outcomes (time, "N passed, N failed", the failed tests), so that anyone can check that the
# suite is green every time, also on a loaded machine.
#   scripts/test_repeat.sh [-n N] [--hogs K] [--keep] [--out FILE]
#     -n N       runs (default 10)
#     --hogs K   K busy loops (one per core: a `stress`-like load) beside every run (default 0)
#     --keep     keep the clones (default: each is deleted after its run, logs kept)
#     --out FILE also write the table there (markdown)
# Clones go to $TMPDIR/auriga_test_repeat/run_<i> with `shared/` linked beside them, as the
# repository expects it (../shared); logs to $TMPDIR/auriga_test_repeat/run_<i>.log.
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
n=10; hogs=0; keep=false; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    -n) n="$2"; shift ;;
    --hogs) hogs="$2"; shift ;;
    --keep) keep=true ;;
    --out) out="$2"; shift ;;
    *) echo "test_repeat.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -d "$repo/../shared" ] || { echo "test_repeat.sh: no ../shared beside the repository" >&2; exit 2; }
if [ -n "$(git status --porcelain --untracked-files=no)" ]; then
  echo "test_repeat.sh: note: uncommitted changes are not tested (each run clones HEAD $(git rev-parse --short HEAD))"
fi

base="${TMPDIR:-/tmp}/auriga_test_repeat"
mkdir -p "$base"
ln -sfn "$(cd "$repo/../shared" && pwd)" "$base/shared"

hog_pids=()
stop_hogs() { for p in "${hog_pids[@]}"; do kill "$p" 2>/dev/null; done; hog_pids=(); }
trap stop_hogs EXIT

rows=()
passed_runs=0
for i in $(seq 1 "$n"); do
  dir="$base/run_$i"
  log="$base/run_$i.log"
  rm -rf "$dir"
  git clone -q --no-hardlinks "$repo" "$dir" || { echo "clone failed" >&2; exit 1; }
  for _ in $(seq 1 "$hogs"); do
    (while :; do :; done) &
    hog_pids+=($!)
  done
  beside=""; [ "$hogs" -gt 0 ] && beside=" (beside $hogs CPU hogs)"
  echo "[repeat] run $i/$n: make test in $dir$beside ..."
  t0=$SECONDS
  (cd "$dir" && make test) > "$log" 2>&1
  rc=$?
  secs=$((SECONDS - t0))
  stop_hogs
  summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
  [ -n "$summary" ] || summary="(no summary line)"
  failed=$(grep '^FAILED: ' "$log" | sed 's/^FAILED: //' | cut -c1-160 | paste -sd ';' -)
  [ $rc -eq 0 ] && passed_runs=$((passed_runs + 1))
  rows+=("| $i | $((secs / 60)) min $((secs % 60)) s | $hogs | $summary | $([ $rc -eq 0 ] && echo pass || echo FAIL) | ${failed:-} |")
  echo "[repeat] run $i: $([ $rc -eq 0 ] && echo pass || echo FAIL), $summary, ${secs} s${failed:+, failed: $failed}"
  $keep || rm -rf "$dir"
done

table="| run | time | CPU hogs | result line | outcome | failed tests |
|---|---|---|---|---|---|
$(printf '%s\n' "${rows[@]}")

$passed_runs of $n runs passed (HEAD $(git rev-parse --short HEAD), $(nproc) cores, $(date -u +%Y-%m-%d))."
echo
echo "$table"
[ -n "$out" ] && echo "$table" > "$out"
[ "$passed_runs" -eq "$n" ]
