#!/usr/bin/env bash
# Quick start, command 1 (the main job): set up, build, reproduce the paper's
# experiments on the data (--quick: under 10 minutes on 2 cores), then run the
# multi-task pipeline (recognise -> generate) on one clip.
#   scripts/main.sh [MANIFEST.tsv]        (default: ../shared/mocap/MANIFEST.tsv)
#   MOTIONGEN_FULL=1 scripts/main.sh      the full reproduction (under 90 minutes)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
manifest=${1:-${MOTIONGEN_MANIFEST:-${MOTIONGEN_DATA_DIR:-$root/../shared/mocap}/MANIFEST.tsv}}
if [ ! -f "$manifest" ]; then
  echo "motiongen: no data at $manifest; fetch CMU trials with: build/motiongen data fetch cmu --subjects 02,09,35 --to data/cmu --index INDEX.tsv, then pass data/cmu/MANIFEST.tsv" >&2
  exit 2
fi
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
mg=$root/build/motiongen
out=$root/out/reproduce
mode=--quick
[ "${MOTIONGEN_FULL:-0}" = 1 ] && { out=$root/out/reproduce-full; mode=; }
"$mg" reproduce --manifest "$manifest" --out "$out" $mode
data=$(dirname "$manifest")
clip=$data/cmu/35/35_01.amc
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
