#!/usr/bin/env bash
# `motiongen reproduce` (tiny config, CMU subjects 02, 07, 09) SIGKILLed with its
# jobs at several moments into one folder: every job recorded as done has its
# whole output, no result, model or report is partial at its final name, and a
# re-run finishes, reusing every recorded job, with the results of an
# uninterrupted run.
# usage: crash_reproduce.sh MOTIONGEN DATA_DIR WORK_DIR [KILLS]
set -euo pipefail
mg=$1 data=$2 work=$3 kills=${4:-3}
rm -rf "$work"
mkdir -p "$work/data"
fail() { echo "FAIL: $*" >&2; exit 1; }
now_ms() { date +%s%3N; }

# A small manifest beside the data (9 jobs): walks, slow walks and runs of three CMU subjects.
ln -s "$data/cmu" "$work/data/cmu"
awk -F'\t' 'NR == 1 || ($2 == "CMU" && ($3 == "02" || $3 == "07" || $3 == "09"))' "$data/MANIFEST.tsv" >"$work/data/MANIFEST.tsv"
run=("$mg" reproduce --manifest "$work/data/MANIFEST.tsv" --mode tiny --seed 3 --threads 2)

# The uninterrupted run, in the folder the killed runs use after it (the
# results name their paths).
t0=$(now_ms)
set +e
"${run[@]}" --out "$work/r" >"$work/ref.out" 2>"$work/ref.err"
want_rc=$?
set -e
span=$(( $(now_ms) - t0 ))
[ -s "$work/r/report.md" ] || { tail -5 "$work/ref.err"; fail "the uninterrupted run wrote no report"; }
mkdir -p "$work/ref"
cp -r "$work/r/results" "$work/r/report.md" "$work/r/results.md" "$work/ref/"

# Every job recorded as done (logs/NAME.cmd) has its whole output; every
# result, model and report at its final name is whole.
check_folder() {
  local d=$1 what=$2
  /usr/bin/python3 - "$d" <<'PY' || fail "$what: a partial output"
import glob, json, os, sys
d = sys.argv[1]
for f in glob.glob(d + "/results/*.json") + glob.glob(d + "/*/summary.json"):
    json.load(open(f))  # a partial JSON does not parse
for cmd in glob.glob(d + "/logs/*.cmd"):
    args = open(cmd).read().split("\n")
    name = os.path.basename(cmd)[:-4]
    if args[0] == "eval" and args[1] == "discriminator":
        out = args[args.index("--out") + 1] + "/summary.json"
    elif "-o" in args:
        out = args[args.index("-o") + 1]
    else:
        out = d + "/results/" + name + ".json"
    assert os.path.exists(out), "%s is recorded as done but %s is missing" % (name, out)
# Whole: the uninterrupted run's headings, and its last line up to the first figure.
outline = lambda text: ([l for l in text.split("\n") if l.startswith("#")], text.rstrip().split("\n")[-1][:20])
for f in ("report.md", "results.md"):
    if os.path.exists(os.path.join(d, f)):
        want = outline(open(os.path.join(os.path.dirname(d), "ref", f)).read())
        assert outline(open(os.path.join(d, f)).read()) == want, f
PY
  for m in "$d"/models/*.gen; do
    [ -e "$m" ] || continue
    "$mg" generate "$m" --seed-clip "$data/cmu/35/35_01.amc" --seed-frames 120 --frames 5 -o "$work/check.bvh" \
      >/dev/null 2>"$work/check.err" || fail "$what: $m does not load: $(cat "$work/check.err")"
  done
  if [ -e "$d/bank/run.gen" ]; then  # a bank scan loads every model in the folder, and no temporary
    "$mg" generate --bank "$d/bank" --styles run:5 --seed-clip "$data/cmu/35/35_01.amc" --seed-frames 120 \
      -o "$work/check.bvh" >/dev/null 2>"$work/check.err" || fail "$what: the bank does not load: $(cat "$work/check.err")"
  fi
}
check_folder "$work/r" "the uninterrupted run"
rm -rf "$work/r"

RANDOM=11
for i in $(seq 1 "$kills"); do
  delay=$(( RANDOM * span * 2 / 3 / 32768 ))  # mostly before the end
  setsid "${run[@]}" --out "$work/r" >"$work/kill$i.out" 2>"$work/kill$i.err" &
  pid=$!
  sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
  kill -KILL -- -"$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  for _ in $(seq 50); do pgrep -g "$pid" >/dev/null || break; sleep 0.1; done
  pgrep -g "$pid" >/dev/null && fail "kill $i: jobs outlived the killed run"
  if [ -d "$work/r" ]; then check_folder "$work/r" "kill $i (${delay} ms)"; fi
done

recorded=$(ls "$work"/r/logs/*.cmd 2>/dev/null | wc -l)
set +e
"${run[@]}" --out "$work/r" >"$work/final.out" 2>"$work/final.err"
rc=$?
set -e
[ "$rc" = "$want_rc" ] || { tail -5 "$work/final.err"; fail "the re-run exited $rc, the uninterrupted run $want_rc"; }
reused=$(grep -c "\] reused " "$work/final.err" || true)
[ "$reused" = "$recorded" ] || fail "the re-run reused $reused jobs of the $recorded recorded as done"
check_folder "$work/r" "the re-run"
for f in "$work"/ref/results/*.json; do
  cmp -s "$f" "$work/r/results/$(basename "$f")" || fail "results/$(basename "$f") differs from the uninterrupted run's"
done
echo "ok: $kills kills over ${span} ms; the re-run reused $reused recorded jobs (exit $rc as uninterrupted)"
