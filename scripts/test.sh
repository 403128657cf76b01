#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run the whole test suite:
# unit, CLI-contract and Blender interop tests (CTest), then each libFuzzer
# target for FUZZ_SECONDS (default 30). Without the shared data the tests
# that read it are reported as skipped, with the reason.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
data=${MOTIONGEN_DATA_DIR:-$root/../shared/mocap}
[ -f "$data/MANIFEST.tsv" ] ||
  echo "test: no data at $data: the tests that read it are reported as skipped (set MOTIONGEN_DATA_DIR)" >&2
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
ctest --test-dir "$root/build" --output-on-failure -j2
"$root/fuzz/run.sh" "${FUZZ_SECONDS:-30}" ${MOTIONGEN_DATA_DIR:+"$MOTIONGEN_DATA_DIR"}
