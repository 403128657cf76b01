#!/usr/bin/env bash
# Quick start, command 1: set up, build, and run the main job.
# For now the main job describes a CMU clip and converts it to BVH.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
data=${MOTIONGEN_DATA_DIR:-$root/../shared/mocap}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" >/dev/null
mg=$root/build/motiongen
mkdir -p "$root/out"
"$mg" info "$data/cmu/35/35_01.amc"
"$mg" convert "$data/cmu/35/35_01.amc" "$root/out/35_01.bvh"
echo "output: $root/out/35_01.bvh (open it in Blender: File > Import > Motion Capture (.bvh))"
