#!/usr/bin/env bash
# A data-parallel training (two ranks) with rank 1 SIGKILLed after the first
# checkpoint: rank 0 ends within its --timeout with a one-line error naming
# rank 1 and writes no model; resuming from rank 0's checkpoint on two ranks
# ends with the very model of an uninterrupted two-rank run, and on one rank
# (another world size) training continues to the last epoch.
# usage: crash_distributed.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
now_ms() { date +%s%3N; }
train=(generator train --manifest "$data/MANIFEST.tsv" --style walk --trials 35_01,35_02,35_03 --hidden 64
       --layers 1 --rollout 2 --window 20 --epochs 12 --threads 1 --seed 3 --dropout 0 --batch 8)
timeout=5

# The uninterrupted run.
"$mg" launch --nproc 2 -- "${train[@]}" -o "$work/ref.gen" >"$work/ref.txt" 2>&1 ||
  fail "the uninterrupted run failed: $(cat "$work/ref.txt")"

# Two ranks started by hand (one command per rank, as on two hosts); rank 1 killed.
rdv=(--world-size 2 --rendezvous "file://$work/store" --timeout "$timeout")
"$mg" "${train[@]}" -o "$work/k.gen" "${rdv[@]}" --rank 0 >"$work/r0.out" 2>"$work/r0.err" &
p0=$!
"$mg" "${train[@]}" -o "$work/k.gen" "${rdv[@]}" --rank 1 >"$work/r1.out" 2>"$work/r1.err" &
p1=$!
while [ ! -e "$work/k.gen.ckpt" ] && kill -0 "$p0" 2>/dev/null; do sleep 0.01; done
sleep 0.2
kill -KILL "$p1" 2>/dev/null || fail "rank 1 ended before it was killed: $(cat "$work/r1.err")"
t0=$(now_ms)
if wait "$p0"; then fail "rank 0 finished although rank 1 was killed"; fi
waited=$(( $(now_ms) - t0 ))
[ "$waited" -le $(( (timeout + 5) * 1000 )) ] || fail "rank 0 took ${waited} ms to stop (timeout ${timeout} s)"
[ "$(wc -l <"$work/r0.err")" -eq 1 ] || fail "rank 0's error is not one line: $(cat "$work/r0.err")"
grep -q "^motiongen: error: .*rank 0 of 2: rank 1 stopped answering" "$work/r0.err" ||
  fail "rank 0's error does not name rank 1: $(cat "$work/r0.err")"
[ ! -e "$work/k.gen" ] || fail "a model was written by the broken run"
[ ! -e "$work/store" ] || fail "the broken run left its file store behind"
cp "$work/k.gen.ckpt" "$work/one.ckpt"

# Resumed on two ranks: the uninterrupted model.
"$mg" launch --nproc 2 -- "${train[@]}" -o "$work/k.gen" --resume "$work/k.gen.ckpt" >"$work/resume.txt" 2>&1 ||
  fail "the resumed run failed: $(cat "$work/resume.txt")"
grep -Eq "^resumed from epoch [0-9]+ " "$work/resume.txt" || fail "no 'resumed from epoch K': $(cat "$work/resume.txt")"
cmp -s "$work/k.gen" "$work/ref.gen" || fail "the resumed model differs from the uninterrupted one"

# Resumed on one rank: training goes on to the last epoch.
"$mg" "${train[@]}" -o "$work/one.gen" --resume "$work/one.ckpt" >"$work/one.txt" 2>&1 ||
  fail "resuming on one rank failed: $(cat "$work/one.txt")"
grep -q "^best epoch [0-9]* of 12:" "$work/one.txt" || fail "one rank did not train to epoch 12: $(cat "$work/one.txt")"
echo "ok: rank 0 stopped ${waited} ms after rank 1 was killed ($(cat "$work/r0.err")); resumed: $(grep -o 'resumed from epoch [0-9]*' "$work/resume.txt")"
