#!/usr/bin/env bash
# `discriminator train --auto quick` on a manifest where one style has a
# single clip: the fallback is stated (that style is trained on in every inner
# fold and never validated), the model is written and recognises.
#   train_auto_single_clip.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$(cd "$2" && pwd) work=$3
rm -rf "$work" && mkdir -p "$work"
ln -s "$data/hdm05" "$work/hdm05"
awk -F'\t' 'NR == 1 || ($2 == "HDM05" && ($7 == "" || ($5 ~ /^(squat|hop)$/ && $3 ~ /^(bd|bk)$/) || ($5 == "rotate" && !seen++)))' \
  "$data/MANIFEST.tsv" > "$work/MANIFEST.tsv"
"$mg" discriminator train --manifest "$work/MANIFEST.tsv" --styles squat,hop,rotate -o "$work/m.recog" \
  --auto quick --threads 2 > "$work/out" 2> "$work/log"
grep -q "^styles: squat ([0-9]* clips), hop ([0-9]* clips), rotate (1 clips)$" "$work/out" || { cat "$work/out"; exit 1; }
grep -Eq "^inner folds: .*rotate.*(every fold|never validated)" "$work/out" || { cat "$work/out"; exit 1; }
clip=$(awk -F'\t' '$5 == "squat" && $3 == "bd" { print $1; exit }' "$work/MANIFEST.tsv")
"$mg" recognize "$work/m.recog" "$work/$clip" --manifest "$work/MANIFEST.tsv" --json > "$work/rec.json"
grep -q '"nearest_style":"squat"' "$work/rec.json" || { cat "$work/rec.json"; exit 1; }
echo "single-clip style stated: $(grep '^inner folds' "$work/out")"
