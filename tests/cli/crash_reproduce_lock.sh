#!/usr/bin/env bash
# Two `motiongen reproduce` runs into one folder: the second refuses (one line
# naming the folder, and the holder's pid), exits non-zero and writes nothing;
# the jobs of a killed run hold the folder until they end; then a run succeeds
# and starts again every job the killed run had not finished.
# usage: crash_reproduce_lock.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work"
mkdir -p "$work/data"
fail() { echo "FAIL: $*" >&2; exit 1; }
ln -s "$data/cmu" "$work/data/cmu"
awk -F'\t' 'NR == 1 || ($2 == "CMU" && ($3 == "02" || $3 == "07" || $3 == "09"))' "$data/MANIFEST.tsv" >"$work/data/MANIFEST.tsv"
r=$work/r
run=("$mg" reproduce --manifest "$work/data/MANIFEST.tsv" --mode tiny --seed 3 --threads 2 --out "$r")
refused() {  # refused PATTERN: the run exits 2 with the one line PATTERN on stderr
  local rc=0
  "${run[@]}" >"$work/second.out" 2>"$work/second.err" || rc=$?
  [ "$rc" = 2 ] || fail "the second run exited $rc: $(tail -2 "$work/second.err")"
  [ "$(wc -l <"$work/second.err")" = 1 ] && grep -Eq "$1" "$work/second.err" ||
    fail "the second run's error is not '$1': $(cat "$work/second.err")"
  [ ! -s "$work/second.out" ] || fail "the second run printed: $(cat "$work/second.out")"
}

# Held by another process (flock(1), no pid in the file): refused, nothing written.
mkdir -p "$r"
: >"$r/.lock"
(exec 9<>"$r/.lock" && flock 9 && exec sleep 60) &
holder=$!
for _ in $(seq 100); do flock -n "$r/.lock" true || break; sleep 0.05; done
refused "^motiongen: error: $r: another motiongen reproduce run holds this folder$"
[ "$(ls -A "$r")" = ".lock" ] && [ ! -s "$r/.lock" ] || fail "the refused run wrote into the folder: $(ls -A "$r")"
kill "$holder"
wait "$holder" 2>/dev/null || true

# Held by a run: refused with its pid.
setsid "${run[@]}" >"$work/first.out" 2>"$work/first.err" &
first=$!
for _ in $(seq 200); do grep -q "start " "$work/first.err" 2>/dev/null && break; sleep 0.05; done
grep -q "start " "$work/first.err" || fail "the first run started no job: $(cat "$work/first.err")"
refused "^motiongen: error: $r: another motiongen reproduce run holds this folder \\(pid $first\\)$"

# The run killed alone: its jobs still running hold the folder.
kill -KILL "$first"
wait "$first" 2>/dev/null || true
if pgrep -g "$first" >/dev/null; then
  rc=0
  "${run[@]}" >"$work/orphans.out" 2>"$work/orphans.err" || rc=$?
  if pgrep -g "$first" >/dev/null; then  # still running after the attempt: it must have been refused
    [ "$rc" = 2 ] && grep -Eq "holds this folder \\(jobs started by pid $first, which has ended, are still running\\)$" \
      "$work/orphans.err" || fail "a run started beside the killed run's jobs: $(cat "$work/orphans.err")"
  fi
fi
for _ in $(seq 600); do pgrep -g "$first" >/dev/null || break; sleep 0.1; done
pgrep -g "$first" >/dev/null && fail "the killed run's jobs did not end"

# Free again: a run succeeds, and reruns the jobs the killed run left unfinished.
"${run[@]}" >"$work/third.out" 2>"$work/third.err" || fail "the run after the kill failed: $(tail -3 "$work/third.err")"
unfinished=$(/usr/bin/python3 - "$work/first.err" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
started = re.findall(r"^ +start +(.*)$", text, re.M)
ended = re.findall(r"^\[\d+/\d+\] \w+ +(.*?)(?: \(\d+ s\))?$", text, re.M)
print("\n".join(t for t in started if t not in ended))
PY
)
while IFS= read -r title; do
  [ -z "$title" ] || grep -qF "start    $title" "$work/third.err" || fail "'$title' was cut short by the kill, yet reused"
done <<<"$unfinished"
echo "ok"
