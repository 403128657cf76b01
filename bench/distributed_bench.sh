#!/usr/bin/env bash
# Data-parallel training throughput on this machine: the style generator's
# 2 x 240 GRU at batch 32 per rank, one torch thread per rank, trained for the
# same epochs on 1 rank and on 2 ranks (motiongen launch), in one run. Prints
# each run's optimiser steps per second, the windows per second over all
# ranks, the ratio of the two runs' rank-steps per second (steps x ranks),
# and the all-reduce's share of step time and milliseconds per step.
# usage: bench/distributed_bench.sh [MOTIONGEN] [DATA_DIR] [EPOCHS] [RANKS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mg=${1:-$root/build/motiongen}
data=${2:-$root/../shared/mocap}
epochs=${3:-10}
ranks=${4:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
train=(generator train --manifest "$data/MANIFEST.tsv" --style walk --trials 35_01,35_02,35_03,35_04,35_05,35_06
       --layers 2 --hidden 240 --batch 32 --threads 1 --epochs "$epochs" --seed 1)
"$mg" "${train[@]}" -o "$work/one.gen" >"$work/one.txt"
"$mg" launch --nproc "$ranks" -- "${train[@]}" -o "$work/many.gen" >"$work/many.txt"
line() { grep "^steps " "$1"; }
steps_per_s() { line "$1" | sed -E 's/^steps [0-9]+, ([0-9.]+) steps\/s.*/\1/'; }
one=$(steps_per_s "$work/one.txt") many=$(steps_per_s "$work/many.txt")
echo "1 rank x 1 thread:  $(line "$work/one.txt")"
echo "$ranks ranks x 1 thread: $(line "$work/many.txt")"
awk -v a="$one" -v b="$many" -v n="$ranks" 'BEGIN {
  printf "windows/s: 1 rank %.1f, %d ranks %.1f\n", a * 32, n, b * 32 * n
  printf "ratio (rank-steps per second, %d ranks / 1 rank): %.2fx\n", n, b * n / a }'
