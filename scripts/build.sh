#!/usr/bin/env bash
# Configures and builds motiongen (Release) in build/.
# MOTIONGEN_WERROR=ON makes warnings errors (scripts/test.sh sets it).
# MOTIONGEN_UNITY=OFF compiles one source file per unit (default ON: the
# libraries' and the CLI's files in unity batches, a faster clean build; a
# change then recompiles its batch).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  ${MOTIONGEN_DATA_DIR:+-DMOTIONGEN_DATA_DIR="$MOTIONGEN_DATA_DIR"} \
  ${MOTIONGEN_WERROR:+-DMOTIONGEN_WERROR="$MOTIONGEN_WERROR"} \
  -DCMAKE_UNITY_BUILD="${MOTIONGEN_UNITY:-ON}" -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
ninja -C "$root/build"
