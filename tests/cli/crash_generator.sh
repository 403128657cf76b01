#!/usr/bin/env bash
# `motiongen generator train` SIGKILLed again and again at random moments
# (during epochs, checkpoints and the model's write), each run resuming from
# the checkpoint the last one left: every file at its final name is absent or
# whole, the next run loads the checkpoint, a leftover temporary is not taken
# for a model by a bank scan, and the last run ends with the very model of an
# uninterrupted training.
# usage: crash_generator.sh MOTIONGEN DATA_DIR WORK_DIR [KILLS]
set -euo pipefail
mg=$1 data=$2 work=$3 kills=${4:-10}
rm -rf "$work"
mkdir -p "$work/ref" "$work/d"
fail() { echo "FAIL: $*" >&2; exit 1; }
now_ms() { date +%s%3N; }
clip=$data/cmu/35/35_01.amc
# Short epochs with a 3 MB checkpoint: a kill lands in its write about one time in six.
train=("$mg" generator train --manifest "$data/MANIFEST.tsv" --style walk --trials 35_01 --hidden 128 --layers 2
       --rollout 1 --window 20 --epochs 30 --threads 1 --seed 5)
bank_scan() { "$mg" generate --bank "$1" --styles walk:10 --seed-clip "$clip" --seed-frames 120 -o "$work/bank.bvh"; }

# The uninterrupted training, and how long an epoch takes.
t0=$(now_ms)
"${train[@]}" -o "$work/ref/walk.gen" >"$work/ref/out.txt" 2>&1 &
pid=$!
while [ ! -e "$work/ref/walk.gen.ckpt" ] && kill -0 "$pid" 2>/dev/null; do sleep 0.01; done
first=$(( $(now_ms) - t0 ))
wait "$pid" || { cat "$work/ref/out.txt"; fail "training exited non-zero"; }
span=$(( $(now_ms) - t0 ))
epoch=$(( (span - first) / 29 + 1 ))
inode() { stat -c %i "$1" 2>/dev/null || echo none; }

d=$work/d
resumes=0 temporaries=0
RANDOM=7
for i in $(seq 1 "$kills"); do
  resume=()
  [ -e "$d/walk.gen.ckpt" ] && resume=(--resume "$d/walk.gen.ckpt") && resumes=$((resumes + 1))
  # Killed within three epochs of its first checkpoint (a new file: a new inode).
  before=$(inode "$d/walk.gen.ckpt")
  "${train[@]}" -o "$d/walk.gen" "${resume[@]}" >"$d/out$i.txt" 2>&1 &
  pid=$!
  while [ "$(inode "$d/walk.gen.ckpt")" = "$before" ] && kill -0 "$pid" 2>/dev/null; do sleep 0.01; done
  delay=$(( RANDOM * epoch * 3 / 32768 ))
  sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
  if kill -KILL "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null || true
  else  # it ended first: then it finished
    wait "$pid" || fail "run $i (${resume[*]:-fresh}) failed: $(tail -1 "$d/out$i.txt")"
  fi
  if [ -e "$d/walk.gen" ]; then  # written last: whole, the uninterrupted model
    cmp -s "$d/walk.gen" "$work/ref/walk.gen" || fail "kill $i (${delay} ms): $d/walk.gen is not the finished model"
  fi
  if ls "$d" | grep -q "tmp-motiongen-$pid\$"; then temporaries=$((temporaries + 1)); fi
done

# The leftovers of killed writes (TARGET.tmp-motiongen-PID, some cut short)
# are not models to a bank scan.
head -c 5000 "$work/ref/walk.gen" >"$d/walk.gen.tmp-motiongen-99999"
cp "$work/ref/walk.gen" "$d/walk.gen.ckpt.tmp-motiongen-99998"
if [ ! -e "$d/walk.gen" ]; then
  if bank_scan "$d" >/dev/null 2>"$d/bank.err" || ! grep -q "no generator model in the folder" "$d/bank.err"; then
    fail "a bank scan took a leftover temporary for a model: $(ls "$d") $(cat "$d/bank.err")"
  fi
fi

# The last run resumes and finishes with the uninterrupted model.
if [ -e "$d/walk.gen.ckpt" ]; then
  "${train[@]}" -o "$d/walk.gen" --resume "$d/walk.gen.ckpt" >"$d/final.txt" 2>&1 ||
    fail "--resume failed: $(tail -1 "$d/final.txt")"
  grep -Eq "^resumed from epoch ([1-9]|[12][0-9]|30) " "$d/final.txt" || fail "no 'resumed from epoch K': $(cat "$d/final.txt")"
else
  "${train[@]}" -o "$d/walk.gen" >"$d/final.txt" 2>&1 || fail "the last run failed: $(tail -1 "$d/final.txt")"
fi
cmp -s "$d/walk.gen" "$work/ref/walk.gen" || fail "the resumed model differs from the uninterrupted one"
bank_scan "$d" >/dev/null 2>"$d/bank.err" || fail "the bank with leftover temporaries does not load: $(cat "$d/bank.err")"
echo "ok: $kills kills (training: ${span} ms, first checkpoint at ${first} ms), $resumes resumed runs, $temporaries killed mid-write"
