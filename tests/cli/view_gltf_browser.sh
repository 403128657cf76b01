#!/usr/bin/env bash
# The viewer opens a glTF file: motiongen converts a CMU walk to .glb, `motiongen
# view` reads it back (through the scene reader) and headless Chromium draws it.
# usage: view_gltf_browser.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
here=$(cd "$(dirname "$0")" && pwd)
"$mg" convert "$data/cmu/35/35_01.amc" "$work/walk.glb" >/dev/null
page=$("$here/view_page.sh" "$mg" "$work" 3000 "$work/walk.glb" --label "walk (glTF)")
body=$(grep -o '<body[^>]*>' <<<"$page")
echo "$body"
grep -q 'data-clips="1"' <<<"$body" || { echo "FAIL: one clip expected"; exit 1; }
grep -q 'data-nonblank="true"' <<<"$body" || { echo "FAIL: the canvas is blank"; exit 1; }
grep -q 'id="frame">frame [0-9]* / 358<' <<<"$page" || { echo "FAIL: frame counter text"; exit 1; }
grep -q '>walk (glTF)<' <<<"$page" || { echo "FAIL: label missing"; exit 1; }
echo ok
