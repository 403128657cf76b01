#!/usr/bin/env bash
# `motiongen reproduce` on the tiny test config: the report and its figures
# are written, its tables carry the same numbers as the evaluation commands
# run by hand with the same seed, and a re-run reuses every job.
# usage: reproduce_cli.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$mg" reproduce --manifest "$data/MANIFEST.tsv" --out "$work/r" --mode tiny --seed 3 >"$work/out.txt" 2>"$work/err.txt" ||
  { tail -20 "$work/err.txt"; fail "reproduce exited non-zero"; }
for f in report.md index.html bank/walk.gen bank/run.gen bank/slow-walk.gen discriminator.disc figures/fig7_baselines.png \
         figures/fig8_walk_rradius.png figures/fig9_run_leap_rhumerus.png disc-cmu-paper/summary.json; do
  [ -s "$work/r/$f" ] || fail "missing $f"
done
grep -q "^report: .*index.html" "$work/out.txt" || fail "no report line on stdout"
grep -q "\[1/" "$work/err.txt" || fail "no progress on stderr"
for t in "Table 1" "Table 4" "Table 5" "Fig. 9" "Style transitions" "Repair of missing joints" "could not be reproduced" "CMU-Mocap"; do
  grep -q "$t" "$work/r/report.md" || fail "report has no '$t'"
  grep -q "$t" "$work/r/index.html" || fail "index.html has no '$t'"
done

# The same evaluation run by hand gives the numbers in the report.
trials=35_01,35_02,35_03,02_01,02_02
"$mg" eval generator "$work/r/bank/walk.gen" --manifest "$data/MANIFEST.tsv" --style walk --trials $trials \
  --seed-frames 120 --horizons 50,100,200 --json >"$work/goal.json"
cmp -s "$work/goal.json" "$work/r/results/goal-walk-residual.json" || fail "eval generator differs from the reproduce result"
row=$(/usr/bin/python3 - "$work/goal.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print("| model | " + " | ".join("%.2f / %.4f" % (r, m) for r, m in zip(j["model"]["rmse_deg"], j["model"]["mse"])) + " |")
PY
)
grep -qF "$row" "$work/r/report.md" || fail "report.md lacks the row '$row'"
"$mg" eval reconstruction "$work/r/bank/run.gen" --manifest "$data/MANIFEST.tsv" --style run --trials 09_08,09_09 \
  --stride 1 --curve rradius.rx --json >"$work/t5.json"
cmp -s "$work/t5.json" "$work/r/results/table5-run-residual.json" || fail "eval reconstruction differs from the reproduce result"
mse=$(/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print('%.4f ± %.4f' % (j['mse']['mean'], j['mse']['sd']))" "$work/t5.json")
grep -q "| ours, residual | [^|]* | $mse |" "$work/r/report.md" || fail "report.md lacks the run reconstruction '$mse'"

# `run` with what reproduce made: three known styles are recognised and
# continued (the readers load the result, N frames longer); an unknown style
# is reported, exit 0, and nothing is written.
for pair in 35/35_01:walk 09/09_08:run 07/07_04:"slow walk"; do
  clip=${pair%%:*} style=${pair#*:}
  out=$work/run_$(basename "$clip").bvh
  "$mg" run "$data/cmu/$clip.amc" --discriminator "$work/r/discriminator.disc" --bank "$work/r/bank" --frames 120 -o "$out" --json >"$work/run.json" ||
    fail "run $clip exited non-zero"
  /usr/bin/python3 - "$work/run.json" "$style" "$out" <<'PY' || fail "run $clip: wrong record"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["style"] == sys.argv[2] and j["accepted"] is True, j
assert j["frames_generated"] == 120 and j["output"] == sys.argv[3], j
PY
  frames=$("$mg" info "$out" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['frames'])")
  want=$(( $("$mg" info "$data/cmu/$clip.amc" --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['frames'])") + 120 ))
  [ "$frames" = "$want" ] || fail "run $clip wrote $frames frames, expected $want"
done
"$mg" run "$data/cmu/02/02_05.amc" --discriminator "$work/r/discriminator.disc" --bank "$work/r/bank" --frames 120 \
  -o "$work/run_unknown.bvh" --json >"$work/run.json" || fail "run on an unknown style exited non-zero"
grep -q '"style":null' "$work/run.json" || fail "punch was not reported as not in the database: $(cat "$work/run.json")"
[ ! -e "$work/run_unknown.bvh" ] || fail "run wrote output for a style not in the database"

# A re-run reuses everything it made.
"$mg" reproduce --manifest "$data/MANIFEST.tsv" --out "$work/r" --mode tiny --seed 3 >/dev/null 2>"$work/err2.txt" || fail "re-run failed"
grep -q " start " "$work/err2.txt" && fail "the re-run started jobs again: $(grep ' start ' "$work/err2.txt" | head -3)"
grep -q "reused" "$work/err2.txt" || fail "the re-run reports no reused job"
echo "ok"
