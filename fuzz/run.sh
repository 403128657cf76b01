#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default
# 30), seeded with fuzz/corpus/<target> (dictionary: fuzz/dict/<target>.dict),
# a few inline inputs and, when the shared data is there, the heads of a few
# real files. JOBS targets run at a time (default 2, one per core). Prints the executions per target; exits 1 on a finding, the
# input that caused it left as $build/crash-<target>-*.
# usage: fuzz/run.sh [SECONDS] [DATA_DIR]
#   env: JOBS; TARGETS (default all: asf amc bvh manifest discriminator_model
#   generator_model); FUZZ_BUILD (build folder, default build-fuzz)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-30}
data=${2:-$root/../shared/mocap}
build=${FUZZ_BUILD:-$root/build-fuzz}
jobs=${JOBS:-2}
targets=${TARGETS:-asf amc bvh manifest discriminator_model generator_model rig_map}
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DMOTIONGEN_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$build" $(for t in $targets; do echo "fuzz_$t"; done) >/dev/null
seeds=$build/seeds
rm -rf "$seeds"
for t in asf amc bvh manifest discriminator_model generator_model rig_map; do
  mkdir -p "$seeds/$t"
  [ -d "$root/fuzz/corpus/$t" ] && cp "$root/fuzz/corpus/$t"/* "$seeds/$t/"
done
# Seeds from the shared data when it is there; the inline ones below always.
[ -f "$data/cmu/35/35.asf" ] && head -c 4000 "$data/cmu/35/35.asf" > "$seeds/asf/cmu.asf"
[ -f "$data/hdm05/asf/HDM_bd.asf" ] && head -c 4000 "$data/hdm05/asf/HDM_bd.asf" > "$seeds/asf/hdm.asf"
printf ':version 1.10\n:name VICON\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n:root\n   order TX TY TZ RX RY RZ\n   axis XYZ\n   position 0 0 0\n   orientation 0 0 0\n:bonedata\n  begin\n     id 1\n     name lfemur\n     direction 0 -1 0\n     length 7\n     axis 0 0 20  XYZ\n    dof rx ry rz\n    limits (-160.0 20.0)\n (-70.0 70.0)\n (-60.0 70.0)\n  end\n:hierarchy\n  begin\n    root lfemur\n  end\n' > "$seeds/asf/small.asf"
[ -f "$data/MANIFEST.tsv" ] && head -c 3000 "$data/MANIFEST.tsv" > "$seeds/manifest/shared.tsv"
printf ':FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 4 5 6\nlfemur 1 2 3\nltibia 4\n2\nltibia 5\nroot 1 2 3 4 5 6\nlfemur 1 2 3\n' > "$seeds/amc/small.amc"
if [ -x "$root/build/motiongen" ] && [ -f "$data/cmu/35/35_01.amc" ]; then
  "$root/build/motiongen" convert "$data/cmu/35/35_01.amc" "$seeds/bvh/full.bvh" --fps 1 >/dev/null
fi
printf 'HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n JOINT b\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 1 2 3\n' > "$seeds/bvh/small.bvh"
# Longest input per target: its default, or its longest seed.
max_len() {
  local len=4096 f
  case $1 in asf | amc | bvh) len=16384 ;; esac
  for f in "$seeds/$1"/*; do
    [ "$(stat -c %s "$f")" -gt "$len" ] && len=$(stat -c %s "$f")
  done
  echo "$len"
}
run_one() {
  local t=$1 log=$build/fuzz_$1.log
  mkdir -p "$build/corpus/$t"
  rm -f "$build/crash-$t-"*
  local dict=()
  [ -f "$root/fuzz/dict/$t.dict" ] && dict=(-dict="$root/fuzz/dict/$t.dict")
  if (cd "$build" && nice -n 10 "$build/fuzz/fuzz_$t" -max_total_time="$secs" -max_len="$(max_len "$t")" -timeout=30 \
        "${dict[@]}" -print_final_stats=1 -artifact_prefix="$build/crash-$t-" "$build/corpus/$t" "$seeds/$t" >"$log" 2>&1); then
    echo "fuzz_$t: ${secs}s, $(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "$log" | cut -d' ' -f2) runs, no findings" \
      >"$build/fuzz_$t.result"
  else
    { echo "fuzz_$t: FOUND A PROBLEM (input: $(ls "$build/crash-$t-"* 2>/dev/null | head -1)); log $log:"
      grep -E "ERROR|SUMMARY|Test unit written" "$log" || tail -30 "$log"; } >"$build/fuzz_$t.result"
    return 1
  fi
}
status=0
running=0
for t in $targets; do
  rm -f "$build/fuzz_$t.result"
  run_one "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
for t in $targets; do cat "$build/fuzz_$t.result"; done
exit $status
