#!/usr/bin/env bash
# `motiongen reproduce` on the tiny test config: the report and its figures
# are written, its tables carry the same numbers as the evaluation commands
# run by hand with the same seed, every figure results.md quotes is the one
# in the jobs' outputs, and a re-run reuses every job.
# usage: reproduce_cli.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$mg" reproduce --manifest "$data/MANIFEST.tsv" --out "$work/r" --mode tiny --seed 3 >"$work/out.txt" 2>"$work/err.txt" ||
  { tail -20 "$work/err.txt"; fail "reproduce exited non-zero"; }
for f in report.md index.html bank/walk.gen bank/run.gen bank/slow-walk.gen discriminator.disc figures/fig7_baselines.png \
         figures/fig8_walk_rradius.png figures/fig9_run_leap_rhumerus.png disc-cmu-paper/summary.json \
         disc-cmu-nested/summary.json disc-cmu-nested/candidates.csv; do
  [ -s "$work/r/$f" ] || fail "missing $f"
done
grep -q "^report: .*index.html" "$work/out.txt" || fail "no report line on stdout"
grep -q "\[1/" "$work/err.txt" || fail "no progress on stderr"
for t in "Discriminator, nested" "Table 1" "Table 4" "Table 5" "Fig. 9" "Style transitions" "Repair of missing joints" "could not be reproduced" "CMU-Mocap"; do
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

# The nested evaluation ran with the quick grid; its choice is the report's auto row.
/usr/bin/python3 - "$work/r/disc-cmu-nested/summary.json" "$work/r/report.md" <<'PY' || fail "nested row"
import json, sys
n = json.load(open(sys.argv[1]))["nested"]
assert len(n["grid"]) == 4, n["grid"]
auto = n["methods"][0]
assert auto["method"] == "auto" and len(auto["accuracy_per_split"]) == 1, auto
row = "| auto | %.1f ± %.1f |" % (100 * auto["accuracy_mean"], 100 * auto["accuracy_sd"])
assert row in open(sys.argv[2]).read(), row
PY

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

# results.md (the form of docs/results.md): every figure of its summary table
# is the value of the JSON field it names, rounded as quoted; its command is
# the job's recorded command line; every table row is report.md's.
# usage: check_results RUN_DIR [RESULTS_MD]
check_results() {
  /usr/bin/python3 - "$1" "${2:-$1/results.md}" <<'PY' || fail "results.md does not match the run's outputs"
import json, os, re, shlex, sys
d = sys.argv[1]
md, report = open(sys.argv[2]).read(), open(d + "/report.md").read()
NUM = re.compile(r"-?\d+(?:\.\d+)?")

def tables(text):
    out, block = [], []
    for line in text.split("\n") + [""]:
        if line.startswith("|"):
            block.append(line)
        elif block:
            out.append([[c.strip() for c in row.strip()[1:-1].split(" | ")] for row in block[2:]])
            block = []
    return out

def lookup(doc, path):
    for token in re.findall(r"\[\d+\]|[^.\[\]]+", path):
        doc = doc[int(token[1:-1])] if token.startswith("[") else doc[token]
    return float(doc)

commit = re.search(r"at commit `([^`]+)`", md).group(1)
assert re.fullmatch(r"[0-9a-f]{7,}|unknown", commit), commit
summary = tables(md.split("## Measured figures", 1)[1])[0]
assert len(summary) >= 20, "only %d summary rows" % len(summary)
for kind in ("Discriminator", "Table 1", "Generator", "Table 4", "Table 5", "Transitions", "Repair", "CMU-Mocap"):
    assert any(row[0].startswith(kind) for row in summary), "no summary row for " + kind
for what, figure, source, command, row_commit in summary:
    quoted = NUM.findall(figure)
    expected, jobs = [], []
    for file, fields in re.findall(r"`([^`]+)` ([^;]+)", source):
        doc = json.load(open(os.path.join(d, file)))
        jobs.append(file[len("results/"):-len(".json")] if file.startswith("results/") else file.split("/")[0])
        for field in fields.split(", "):
            scale, _, path = field.rpartition(" × ")
            expected.append((float(scale) if scale else 1.0) * lookup(doc, path))
    assert len(quoted) == len(expected) > 0, (what, quoted, expected)
    for q, v in zip(quoted, expected):
        decimals = len(q.split(".")[1]) if "." in q else 0
        assert "%.*f" % (decimals, v) == q, "%s: quotes %s, the output holds %r" % (what, q, v)
    assert row_commit == "`%s`" % commit, (what, row_commit)
    commands = [c.strip("`") for c in command.split("; ")]
    assert len(commands) == len(jobs), (what, commands)
    for job, cmd in zip(jobs, commands):
        lines = open(os.path.join(d, "logs", job + ".cmd")).read().split("\n")
        args = [a.replace(d, "DIR") for a in lines[: next(i for i, l in enumerate(lines) if l.startswith(("build ", "generator recipe ")))]]
        assert shlex.split(cmd) == ["motiongen"] + args, (what, cmd, args)
skeleton = lambda row: (tuple(NUM.sub("#", c) for c in row), [float(x) for c in row for x in NUM.findall(c)])
report_rows = {}
for t in tables(report):
    for row in t:
        report_rows.setdefault(skeleton(row)[0], []).append(skeleton(row)[1])
rows = 0
for t in tables(md.split("## Measured figures", 1)[1])[1:]:
    for row in t:
        key, numbers = skeleton(row)
        assert numbers in report_rows.get(key, []), "results.md row not in report.md: %s" % row
        rows += 1
assert rows > 20 and md.count("Measured at commit `%s` by" % commit) > 10, (rows, md.count("Measured at commit"))
PY
}
check_results "$work/r"
# ... and the check fails on a results.md with one figure off by one in its last digit.
/usr/bin/python3 - "$work/r/results.md" "$work/bad.md" <<'PY'
import re, sys
lines = open(sys.argv[1]).read().split("\n")
i = next(i for i, l in enumerate(lines) if l.startswith("| Generator, held-out walks"))
cells = lines[i].split(" | ")
cells[1] = re.sub(r"\d(?=\D*$)", lambda m: str((int(m.group()) + 1) % 10), cells[1])
lines[i] = " | ".join(cells)
open(sys.argv[2], "w").write("\n".join(lines))
PY
cmp -s "$work/bad.md" "$work/r/results.md" && fail "could not change a figure of results.md"
( check_results "$work/r" "$work/bad.md" ) 2>/dev/null && fail "the results.md check passes a wrong figure"

# A re-run reuses everything it made (and writes results.md again).
"$mg" reproduce --manifest "$data/MANIFEST.tsv" --out "$work/r" --mode tiny --seed 3 >/dev/null 2>"$work/err2.txt" || fail "re-run failed"
grep -q " start " "$work/err2.txt" && fail "the re-run started jobs again: $(grep ' start ' "$work/err2.txt" | head -3)"
grep -q "reused" "$work/err2.txt" || fail "the re-run reports no reused job"
check_results "$work/r"
echo "ok"
