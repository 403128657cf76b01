#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default 30),
# seeded with the heads of a few shared real files.
# usage: fuzz/run.sh [SECONDS] [DATA_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-30}
data=${2:-$root/../shared/mocap}
build=$root/build-fuzz
CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DMOTIONGEN_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$build" fuzz_asf fuzz_amc fuzz_bvh >/dev/null
seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds"/{asf,amc,bvh}
# Seeds from the shared data when it is there; the inline ones below always.
[ -f "$data/cmu/35/35.asf" ] && head -c 4000 "$data/cmu/35/35.asf" > "$seeds/asf/cmu.asf"
[ -f "$data/hdm05/asf/HDM_bd.asf" ] && head -c 4000 "$data/hdm05/asf/HDM_bd.asf" > "$seeds/asf/hdm.asf"
printf ':version 1.10\n:name VICON\n:units\n  mass 1.0\n  length 0.45\n  angle deg\n:root\n   order TX TY TZ RX RY RZ\n   axis XYZ\n   position 0 0 0\n   orientation 0 0 0\n:bonedata\n  begin\n     id 1\n     name lfemur\n     direction 0 -1 0\n     length 7\n     axis 0 0 20  XYZ\n    dof rx ry rz\n    limits (-160.0 20.0)\n (-70.0 70.0)\n (-60.0 70.0)\n  end\n:hierarchy\n  begin\n    root lfemur\n  end\n' > "$seeds/asf/small.asf"
printf ':FULLY-SPECIFIED\n:DEGREES\n1\nroot 1 2 3 4 5 6\nlfemur 1 2 3\nltibia 4\n2\nltibia 5\nroot 1 2 3 4 5 6\nlfemur 1 2 3\n' > "$seeds/amc/small.amc"
if [ -x "$root/build/motiongen" ] && [ -f "$data/cmu/35/35_01.amc" ]; then
  "$root/build/motiongen" convert "$data/cmu/35/35_01.amc" "$seeds/bvh/full.bvh" --fps 1 >/dev/null
fi
printf 'HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n JOINT b\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0 1 2 3\n' > "$seeds/bvh/small.bvh"
status=0
for t in asf amc bvh; do
  mkdir -p "$build/corpus/$t"
  log=$build/fuzz_$t.log
  if (cd "$build" && "$build/fuzz/fuzz_$t" -max_total_time="$secs" -max_len=16384 -print_final_stats=1 \
        "$build/corpus/$t" "$seeds/$t" >"$log" 2>&1); then
    echo "fuzz_$t: ${secs}s, $(grep -m1 -o 'stat::number_of_executed_units: [0-9]*' "$log" | cut -d' ' -f2) runs, no findings"
  else
    echo "fuzz_$t: FOUND A PROBLEM (crash input in $build); log:"
    grep -E "ERROR|SUMMARY|Test unit written" "$log" || tail -30 "$log"
    status=1
  fi
done
exit $status
