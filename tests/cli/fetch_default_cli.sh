#!/usr/bin/env bash
# `motiongen data fetch cmu` with nothing asked for fetches the default set
# (data/cmu-default.tsv) with its style labels, from a local HTTP server on
# 127.0.0.1 whose subjects/ links to the shared CMU data; and a site that
# cannot be reached is one line on stderr, exit 2, nothing written.
# usage: fetch_default_cli.sh MOTIONGEN DATA_DIR DEFAULT_SET WORK_DIR
set -euo pipefail
mg=$1 data=$2 list=$3 work=$4
. "$(dirname "$0")/local_cmu_site.sh"
start_local_cmu_site "$data" "$work"

set +e
"$mg" data fetch cmu --to "$work/got" --base-url "http://127.0.0.1:$port" >"$work/out" 2>"$work/err"
rc=$?
set -e
# The shared copy lacks the ASF of the subjects that borrow another's (exit 1,
# each named); nothing else may be missing.
[ "$rc" = 0 ] || [ "$rc" = 1 ] || { cat "$work/out" "$work/err"; echo "FAIL: default fetch exit $rc"; exit 1; }
if grep -v -E '^motiongen: warning: missing subjects/([0-9]+)/\1\.asf \(HTTP 404\)$' "$work/err" | grep -q .; then
  cat "$work/err"; echo "FAIL: more than borrowed skeletons missing"; exit 1
fi
trials=$(grep -v '^#' "$list" | grep -c $'\t')
amc=$(awk -F'\t' 'NR > 1 && $1 ~ /\.amc$/' "$work/got/MANIFEST.tsv" | wc -l)
[ "$amc" = "$trials" ] || { echo "FAIL: $amc AMC rows in the manifest, $trials trials in $list"; exit 1; }
# Every trial carries its label from the list.
while IFS=$'\t' read -r trial style; do
  case $trial in '#'*|'') continue ;; esac
  subj=${trial%%_*}
  got=$(awk -F'\t' -v p="$subj/$trial.amc" '$1 == p { print $5 }' "$work/got/MANIFEST.tsv")
  [ "$got" = "$style" ] || { echo "FAIL: $trial labelled '$got', the list says '$style'"; exit 1; }
done < "$list"
"$mg" info "$work/got/35/35_01.amc" --json | grep -q '"frames":358' || { echo "FAIL: fetched clip does not load"; exit 1; }

# No network: a port nobody listens on.
kill $server; wait $server 2>/dev/null || true
set +e
"$mg" data fetch cmu --to "$work/none" --trials 35_01 --base-url "http://127.0.0.1:$port" >"$work/out2" 2>"$work/err2"
rc=$?
set -e
cat "$work/err2"
[ "$rc" = 2 ] || { echo "FAIL: unreachable site: exit $rc, expected 2"; exit 1; }
[ "$(wc -l < "$work/err2")" = 1 ] || { echo "FAIL: unreachable site: not one line on stderr"; exit 1; }
grep -q "^motiongen: error: cannot reach http://127.0.0.1:$port" "$work/err2" || { echo "FAIL: the line does not say so"; exit 1; }
[ ! -s "$work/out2" ] || { echo "FAIL: unreachable site printed a summary"; exit 1; }
[ ! -e "$work/none/MANIFEST.tsv" ] || { echo "FAIL: unreachable site wrote a manifest"; exit 1; }
echo ok
