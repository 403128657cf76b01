#!/usr/bin/env bash
# A real client of our BVH: motiongen converts a CMU clip to BVH, headless
# Blender 3.4 imports it and exports it again, and blender_check compares.
# usage: blender_interop.sh MOTIONGEN BLENDER_CHECK DATA_DIR WORK_DIR
set -euo pipefail
motiongen=$1 check=$2 data=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
for clip in cmu/35/35_01.amc cmu/09/09_01.amc; do
  name=$(basename "$clip" .amc)
  "$motiongen" convert "$data/$clip" "$work/$name.bvh"
  blender -b --factory-startup --python "$here/blender_bvh.py" -- \
    "$work/$name.bvh" "$work/$name.blender.bvh" "$work/$name.json" > "$work/$name.blender.log" 2>&1 ||
    { cat "$work/$name.blender.log"; exit 1; }
  "$check" "$work/$name.bvh" "$work/$name.blender.bvh" "$work/$name.json"
done
