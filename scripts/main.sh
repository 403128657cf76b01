#!/usr/bin/env bash
# Quick start, command 1 (the main job): set up, build, reproduce the paper's
# experiments on the data (--quick: under 10 minutes on 2 cores), then run the
# multi-task pipeline (recognise -> generate) on one clip.
#   scripts/main.sh [MANIFEST.tsv]        (default: ../shared/mocap/MANIFEST.tsv)
#   MOTIONGEN_FULL=1 scripts/main.sh      the full reproduction (under 90 minutes)
# Without a manifest given and none at the default place, the default CMU set
# (data/cmu-default.tsv) is fetched into data/cmu/ (MOTIONGEN_CMU_URL: another
# site with CMU's subjects/NN/ layout) and the job runs on it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
manifest=${1:-${MOTIONGEN_MANIFEST:-${MOTIONGEN_DATA_DIR:-$root/../shared/mocap}/MANIFEST.tsv}}
if [ ! -f "$manifest" ] && [ -n "${1:-}${MOTIONGEN_MANIFEST:-}" ]; then
  echo "motiongen: no data at $manifest" >&2
  exit 2
fi
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
mg=$root/build/motiongen
if [ ! -f "$manifest" ]; then
  fetched=$root/data/cmu
  echo "main: no data at $manifest; fetching the default CMU set (data/cmu-default.tsv) into data/cmu" >&2
  rc=0
  "$mg" data fetch cmu --to "$fetched" ${MOTIONGEN_CMU_URL:+--base-url "$MOTIONGEN_CMU_URL"} >/dev/null || rc=$?
  # 1: some files were missing (named above) and the rest is there; 2: nothing could be fetched.
  [ "$rc" -le 1 ] && [ -f "$fetched/MANIFEST.tsv" ] || exit "$((rc ? rc : 1))"
  manifest=$fetched/MANIFEST.tsv
fi
out=$root/out/reproduce
mode=--quick
[ "${MOTIONGEN_FULL:-0}" = 1 ] && { out=$root/out/reproduce-full; mode=; }
"$mg" reproduce --manifest "$manifest" --out "$out" $mode
data=$(dirname "$manifest")
clip=$data/cmu/35/35_01.amc
[ -f "$clip" ] || clip=$data/35/35_01.amc  # the fetched default set
[ -f "$clip" ] || clip=$(awk -F'\t' 'NR > 1 && $5 == "walk" && $1 ~ /\.amc$/ { print $1; exit }' "$manifest" | sed "s|^|$data/|")
rm -f "$root/out/run/continued.bvh" "$root/out/run/continued.json"
mkdir -p "$root/out/run"
"$mg" run "$clip" --discriminator "$out/discriminator.disc" --bank "$out/bank" --frames 480 -o "$root/out/run/continued.bvh"
echo "report:    $out/index.html (and report.md)"
if [ -f "$root/out/run/continued.bvh" ]; then
  echo "generated: $root/out/run/continued.bvh (+ continued.json); models in $out/bank"
else
  echo "generated: nothing (the clip's style is not in the database; add --style S to force one)"
fi
echo "view:      $mg view $clip $root/out/run/continued.bvh --label original"
