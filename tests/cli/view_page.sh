#!/usr/bin/env bash
# Starts `motiongen view ARGS... --port 0`, loads its page in headless
# Chromium with a virtual time budget, prints the page's DOM and stops the
# viewer. Exit 1 (with the viewer's output) when it does not start.
# usage: view_page.sh MOTIONGEN WORK_DIR BUDGET_MS VIEW_ARGS...
set -euo pipefail
mg=$1 work=$2 budget=$3
shift 3
mkdir -p "$work"
"$mg" view "$@" --port 0 >"$work/server.out" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
url=""
for _ in $(seq 100); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$work/server.out" || true)
  [ -n "$url" ] && break
  sleep 0.1
done
[ -n "$url" ] || { echo "FAIL: the viewer did not start"; cat "$work/server.out"; exit 1; }
timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --disable-quic --user-data-dir="$work/profile-$budget" --window-size=1000,700 \
  --virtual-time-budget="$budget" --dump-dom "$url" 2>/dev/null
