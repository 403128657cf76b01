#!/usr/bin/env bash
# Quick start, command 2: set up, build, and run every gate.
# usage: scripts/test.sh [--full]
#   default  format check; Release build with warnings as errors; every CTest
#            test (unit, CLI contract, Blender interop, install); ASan + UBSan
#            over every test that needs no libtorch (scripts/sanitize.sh
#            address); each libFuzzer target for FUZZ_SECONDS (default 10).
#   --full   also ASan + UBSan over every test, torch ones included
#            (sanitize.sh address --full), and TSan over the multi-threaded
#            code's tests (sanitize.sh thread).
# Without the shared data the tests that read it are reported as skipped, with
# the reason.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
full=
case ${1:-} in
  "") ;;
  --full) full=--full ;;
  *) echo "usage: scripts/test.sh [--full]" >&2; exit 2 ;;
esac
data=${MOTIONGEN_DATA_DIR:-$root/../shared/mocap}
[ -f "$data/MANIFEST.tsv" ] ||
  echo "test: no data at $data: the tests that read it are reported as skipped (set MOTIONGEN_DATA_DIR)" >&2
step() { echo "== test: $* ($(date -u +%H:%M:%S))"; }
step setup
"$root/scripts/setup.sh"
step format check
"$root/scripts/format.sh" --check
step "build (warnings are errors)"
MOTIONGEN_WERROR=ON "$root/scripts/build.sh"
step ctest
ctest --test-dir "$root/build" --output-on-failure -j2
step "sanitizers: address${full:+ $full}"
"$root/scripts/sanitize.sh" address $full
if [ -n "$full" ]; then
  step "sanitizers: thread"
  "$root/scripts/sanitize.sh" thread
fi
step fuzz
"$root/fuzz/run.sh" "${FUZZ_SECONDS:-10}" ${MOTIONGEN_DATA_DIR:+"$MOTIONGEN_DATA_DIR"}
step done
