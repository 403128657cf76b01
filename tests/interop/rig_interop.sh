#!/usr/bin/env bash
# A user's rig in, the same rig out: `motiongen run` on the Xia walk (a CMU
# skeleton as BVH with the CMU-as-BVH joint names) writes a BVH in the Xia
# rig, which headless Blender 3.4 imports with the same joint names, frame
# count and frame rate, and which the viewer draws (headless Chromium).
# usage: rig_interop.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work/bank"
xia=$data/third-party/xia-neutral_01_000.bvh
"$mg" discriminator train --manifest "$data/MANIFEST.tsv" --styles "walk,slow walk,run,run/jog,jump,forward jump" \
  -o "$work/cmu.disc" --threads 2 --auto off >/dev/null
"$mg" generator train --manifest "$data/MANIFEST.tsv" --style walk --subjects 35 -o "$work/bank/walk.gen" \
  --hidden 8 --layers 1 --epochs 1 --threads 1 >/dev/null
rm -f "$work/bank/"*.ckpt
"$mg" run "$xia" --discriminator "$work/cmu.disc" --bank "$work/bank" --frames 240 --style walk \
  -o "$work/xia_cont.bvh" --json > "$work/run.json"
cat "$work/run.json"
/usr/bin/python3 - "$work/run.json" "$xia" "$work/xia_cont.bvh" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
assert run["rig"] == "cmu-bvh", run
assert run["frames_read"] == 327 and run["frames_dropped"] == 0 and run["frames_generated"] == 240, run
assert run["frames_written"] == 567, run
def hierarchy(path):
    text = open(path).read()
    return [l.split()[1] for l in text.split("MOTION")[0].splitlines() if l.split()[:1] in (["ROOT"], ["JOINT"])]
assert hierarchy(sys.argv[2]) == hierarchy(sys.argv[3]), "the output's joints are not the input's"
PY
blender -b --factory-startup --python "$here/blender_bvh.py" -- "$work/xia_cont.bvh" "$work/xia_cont.blender.bvh" \
  "$work/blender.json" > "$work/blender.log" 2>&1 || { cat "$work/blender.log"; exit 1; }
/usr/bin/python3 - "$work/blender.json" "$xia" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
joints = [l.split()[1] for l in text.split("MOTION")[0].splitlines() if l.split()[:1] in (["ROOT"], ["JOINT"])]
assert sorted(b["bone_names"]) == sorted(joints), (b["bone_names"], joints)
assert b["frames"] == 567, b
assert abs(b["fps"] - 120) < 0.5, b
print("blender: %d bones named as the Xia rig's joints, %d frames at %g fps" % (b["bones"], b["frames"], b["fps"]))
PY
if command -v chromium >/dev/null; then
  page=$("$here/../cli/view_page.sh" "$mg" "$work" 3000 "$work/xia_cont.bvh" --label continued)
  grep -q 'data-nonblank="true"' <<<"$page" || { echo "FAIL: the viewer's canvas is blank"; exit 1; }
  grep -q 'id="frame">frame [0-9]* / 567<' <<<"$page" || { echo "FAIL: the viewer's frame counter"; exit 1; }
  echo "viewer: draws the continued Xia walk (567 frames)"
fi
echo ok
