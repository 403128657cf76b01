#!/usr/bin/env bash
# `eval discriminator --auto quick` end to end on a small HDM05 manifest (one
# clip per actor of four of the ten classes): the nested summary, the candidate table and the
# confusion matrices are written, every outer split records its inner scores
# and its choice, and the open-set runs reuse them.
#   nested_eval.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
ln -s "$data/hdm05" "$work/hdm05"
awk -F'\t' 'NR == 1 || ($2 == "HDM05" && ($7 == "" || ($5 ~ /^(squat|hop|rotate|grab)$/ && !seen[$3 "|" $5]++)))' \
  "$data/MANIFEST.tsv" > "$work/MANIFEST.tsv"
"$mg" eval discriminator --manifest "$work/MANIFEST.tsv" --dataset hdm05 --auto quick --out "$work/out" 2> "$work/log"
python3 - "$work/out" <<'PY'
import csv, json, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
n = s["nested"]
assert s["dataset"] == "hdm05" and len(s["styles"]) == 10, s.keys()
assert len(n["grid"]) == 4, n["grid"]
splits = n["outer_splits"]
assert [f["split"] for f in splits] == ["hold out subject " + a for a in ("bd", "bk", "dg", "mm")], splits
for f in splits:
    assert f["inner_folds"].startswith("by subject (3 subjects"), f["inner_folds"]
    assert len(f["candidates"]) == 4 and f["chosen"] in [c["candidate"] for c in f["candidates"]], f
    assert len(f["limits"]) == 4
methods = [m["method"] for m in n["methods"]]
assert methods[0] == "auto" and "svm" in methods and "minirocket" in methods, methods
auto = n["methods"][0]
assert len(auto["accuracy_per_split"]) == 4 and all(0 <= a <= 1 for a in auto["accuracy_per_split"])
assert auto["chosen_per_split"] == [f["chosen"] for f in splits]
assert sum(map(sum, auto["confusion"])) == 16, auto["confusion"]
runs = n["open_set"]["runs"]  # the four classes the manifest has, each left out in turn
assert sorted(r["left_out"] for r in runs) == ["grab", "hop", "rotate", "squat"], runs
assert all(r["unknown_clips"] == 4 and 0 <= r["auroc"] <= 1 for r in runs), runs
rows = list(csv.DictReader(open(out + "/candidates.csv")))
assert len(rows) == 16 and sum(int(r["chosen"]) for r in rows) == 4, rows
open(out + "/confusion_auto.csv").read()
print("nested summary ok:", round(auto["accuracy_pooled"], 3))
PY
