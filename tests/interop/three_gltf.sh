#!/usr/bin/env bash
# three.js as a client of our glTF: motiongen converts CMU clips to .glb, the
# viewer's three.js (GLTFLoader, AnimationMixer, under Node) poses it at every
# frame and its bones' world positions are compared with motiongen's.
# usage: three_gltf.sh MOTIONGEN WEB_DIR DATA_DIR WORK_DIR
set -euo pipefail
motiongen=$1 web=$2 data=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
for clip in cmu/35/35_01.amc cmu/09/09_01.amc; do
  name=$(basename "$clip" .amc)
  "$motiongen" convert "$data/$clip" "$work/$name.glb" >/dev/null
  "$motiongen" convert "$data/$clip" "$work/$name.bvh" >/dev/null
  "$motiongen" export "$work/$name.bvh" --what positions --dtype float64 -o "$work/$name.npy" --json > "$work/$name.meta"
  /usr/bin/python3 - "$work/$name" <<'PY'
import json, sys
import numpy as np
base = sys.argv[1]
meta = json.load(open(base + ".meta"))
p = np.load(base + ".npy")
keep = [i for i, n in enumerate(meta["names"]) if not n.endswith(".end")]
json.dump({"names": [meta["names"][i] for i in keep], "positions": p[:, keep].tolist()}, open(base + ".json", "w"))
PY
  fps=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["fps"])' "$work/$name.meta")
  node "$here/three_gltf.mjs" "$web" "$work/$name.glb" "$work/$name.json" "$fps"
done
