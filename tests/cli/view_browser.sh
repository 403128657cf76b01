#!/usr/bin/env bash
# `motiongen view` driven by headless Chromium: the page loads, the canvas is
# not blank, the frame counter advances, and both clips show with their labels.
# usage: view_browser.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
here=$(cd "$(dirname "$0")" && pwd)
late=$("$here/view_page.sh" "$mg" "$work" 3000 "$data/cmu/35/35_01.amc" "$data/cmu/09/09_01.amc" --label original \
  --label "second clip")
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
