#!/usr/bin/env bash
# `motiongen view` driven by headless Chromium: the page loads, the canvas is
# not blank, the frame counter advances, and both clips show with their labels.
# usage: view_browser.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$mg" view "$data/cmu/35/35_01.amc" "$data/cmu/09/09_01.amc" --label original --label "second clip" --port 0 >"$work/server.out" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
url=""
for _ in $(seq 100); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$work/server.out" || true)
  [ -n "$url" ] && break
  sleep 0.1
done
[ -n "$url" ] || { echo "FAIL: the viewer did not start"; cat "$work/server.out"; exit 1; }
dump() {
  timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
    --disable-sync --no-first-run --disable-quic --user-data-dir="$work/profile-$1" --window-size=1000,700 \
    --virtual-time-budget="$1" --dump-dom "$url" 2>/dev/null
}
late=$(dump 3000)
body=$(grep -o '<body[^>]*>' <<<"$late")
echo "$body"
grep -q 'data-clips="2"' <<<"$body" || { echo "FAIL: two clips expected"; exit 1; }
grep -q 'data-nonblank="true"' <<<"$body" || { echo "FAIL: the canvas is blank"; exit 1; }
advances=$(grep -o 'data-advances="[0-9]*"' <<<"$body" | grep -o '[0-9]*' || true)
echo "the frame counter moved on $advances times"
[ -n "$advances" ] && [ "$advances" -ge 10 ] || { echo "FAIL: the frame counter does not advance"; exit 1; }
grep -q '>original<' <<<"$late" && grep -q '>second clip<' <<<"$late" || { echo "FAIL: labels missing"; exit 1; }
grep -q 'id="frame">frame [0-9]* / 358<' <<<"$late" || { echo "FAIL: frame counter text"; exit 1; }
echo ok
