#!/usr/bin/env bash
# `motiongen data fetch cmu` against a local HTTP server on 127.0.0.1 (Python's
# http.server over a folder whose subjects/ links to the shared CMU data).
# usage: fetch_cli.sh MOTIONGEN DATA_DIR WORK_DIR
set -euo pipefail
mg=$1 data=$2 work=$3
. "$(dirname "$0")/local_cmu_site.sh"
start_local_cmu_site "$data" "$work"
set +e
"$mg" data fetch cmu --trials 35_01,09_01 --to "$work/got" --base-url "http://127.0.0.1:$port" \
  --index "$data/cmu/INDEX-descriptions.tsv" >"$work/out" 2>"$work/err"
rc=$?
set -e
cat "$work/out" "$work/err"
[ "$rc" = 1 ] || { echo "FAIL: exit $rc, expected 1 (09.asf is missing)"; exit 1; }
grep -q "^motiongen: warning: missing subjects/09/09.asf (HTTP 404)$" "$work/err" || { echo "FAIL: missing file not named"; exit 1; }
grep -q "^fetched 3 files, 0 already present, 1 missing" "$work/out" || { echo "FAIL: summary"; exit 1; }
"$mg" info "$work/got/09/09_01.amc" --json | grep -q '"frames":148' || { echo "FAIL: fetched clip does not load via its manifest"; exit 1; }
echo ok
