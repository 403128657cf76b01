#!/usr/bin/env bash
# The style generators on the architectures (GRU recipe, DCT-domain predictor with relative and with
# absolute inputs), chosen honestly:
# for each style, every fourth training trial starting with the second is set aside as validation;
# each candidate trains on the other trials and is scored on them (mean RMSE over the horizons);
# the lowest is the choice. Then every candidate trains on all the style's training trials with two
# seeds and is scored on the held-out clips, where the four baselines are measured in the same command.
#
# usage: scripts/experiments/style-architectures.sh OUT [SPLIT_DATA]
#   OUT         folder for models, logs and results (JSON per evaluation, summary.tsv)
#   SPLIT_DATA  the data/ folder of a `motiongen reproduce` run (the long takes split in time); without
#               it the slow walk is skipped
# env: MOTIONGEN (binary, default build/motiongen), SHARED (default ../shared), MINUTES (per model, 5),
#      ARCHS (candidates, default "residual dct dct-abs"), STYLES (default "walk run slow")
set -euo pipefail
out=${1:?usage: $0 OUT [SPLIT_DATA]}
split=${2:-}
mg=${MOTIONGEN:-build/motiongen}
shared=${SHARED:-../shared}
minutes=${MINUTES:-5}
archs=${ARCHS:-residual dct dct-abs}
styles=${STYLES:-walk run slow}
for a in $archs; do
  case $a in residual | dct | dct-abs) ;; *) echo "unknown candidate '$a' in ARCHS (residual, dct, dct-abs)" >&2; exit 2 ;; esac
done
for st in $styles; do
  case $st in walk | run | slow) ;; *) echo "unknown style '$st' in STYLES (walk, run, slow)" >&2; exit 2 ;; esac
done
manifest=$shared/mocap/MANIFEST.tsv
mkdir -p "$out"
summary=$out/summary.tsv
[ -f "$summary" ] || printf 'style\tphase\tarch\tseed\thorizons\tmodel_rmse\tzero\tconst\tseed_mean\tnn\tfoot_model\tfoot_real\n' >"$summary"

# every fourth trial starting with the second
carve() { echo "$1" | tr ',' '\n' | awk 'NR % 4 == 2' | paste -sd, -; }
rest() { echo "$1" | tr ',' '\n' | awk 'NR % 4 != 2' | paste -sd, -; }

arch_args() {  # arch extra...
  case $1 in
    residual) echo "--arch residual --layers 2 --hidden 240" ;;
    dct) echo "--arch dct" ;;
    dct-abs) echo "--arch dct --dct-input absolute" ;;
  esac
}

train() {  # name manifest style trials arch seed extra
  local name=$1 man=$2 style=$3 trials=$4 arch=$5 seed=$6 extra=$7
  [ -f "$out/$name.gen" ] && return 0
  # shellcheck disable=SC2046,SC2086
  "$mg" generator train --manifest "$man" --style "$style" --trials "$trials" -o "$out/$name.gen" \
    $(arch_args "$arch") $extra --seed "$seed" --threads 1 --max-minutes "$minutes" --epochs 1000 \
    >"$out/$name.train.log" 2>&1
}

evaluate() {  # name style phase arch seed man trials database seed_frames horizons
  local name=$1 style=$2 phase=$3 arch=$4 seed=$5 man=$6 trials=$7 db=$8 sf=$9 hz=${10}
  "$mg" eval generator "$out/$name.gen" --manifest "$man" --style "$style" --trials "$trials" \
    --database-trials "$db" --seed-frames "$sf" --horizons "$hz" --json >"$out/$name.$phase.json"
  /usr/bin/python3 - "$out/$name.$phase.json" "$style" "$phase" "$arch" "$seed" "$hz" >>"$summary" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
f = lambda m: ",".join("-" if v is None else f"{v:.2f}" for v in r[m]["rmse_deg"])
fs = r.get("foot_skating") or {}
g = lambda k: "-" if fs.get(k) is None else f"{fs[k]:.2f}"
print("\t".join(sys.argv[2:7] + [f("model"), f("zero_velocity"), f("constant_velocity"), f("seed_mean"),
                                 f("nearest_neighbour"), g("model"), g("real")]))
EOF
}

mean_rmse() { /usr/bin/python3 -c 'import json,sys; v=[x for x in json.load(open(sys.argv[1]))["model"]["rmse_deg"] if x is not None]; print(sum(v)/len(v))' "$1"; }

style_run() {  # key style manifest train_trials test_manifest test_trials test_database seed_frames horizons extra
  local key=$1 style=$2 man=$3 train_trials=$4 test_man=$5 test_trials=$6 test_db=$7 sf=$8 hz=$9 extra=${10}
  local val fit best="" best_err=""
  val=$(carve "$train_trials")
  fit=$(rest "$train_trials")
  echo "$style: validation $val, candidates train on $fit"
  for arch in $archs; do
    train "$key-$arch-val" "$man" "$style" "$fit" "$arch" 1 "$extra"
    evaluate "$key-$arch-val" "$style" validation "$arch" 1 "$man" "$val" "$fit" "$sf" "$hz"
    err=$(mean_rmse "$out/$key-$arch-val.validation.json")
    echo "  $arch validation mean RMSE $err"
    if [ -z "$best" ] || /usr/bin/python3 -c "import sys; sys.exit(0 if $err < $best_err else 1)"; then
      best=$arch best_err=$err
    fi
  done
  echo "$style: chosen $best" | tee -a "$out/choices.txt"
  for arch in "$best" $(for a in $archs; do [ "$a" = "$best" ] || echo "$a"; done); do
    for seed in 1 2; do
      train "$key-$arch-s$seed" "$man" "$style" "$train_trials" "$arch" "$seed" "$extra"
      evaluate "$key-$arch-s$seed" "$style" test "$arch" "$seed" "$test_man" "$test_trials" "$test_db" "$sf" "$hz"
    done
  done
}

walk_train=35_04,35_05,35_06,35_07,35_08,35_09,35_10,35_11
run_train=09_01,09_02,09_03,09_04,09_05,09_06,09_07
want() { case " $styles " in *" $1 "*) return 0 ;; esac; return 1; }
want walk && style_run walk walk "$manifest" $walk_train "$manifest" 35_01,35_02,35_03,02_01,02_02 $walk_train 120 50,100,200 ""
want run && style_run run run "$manifest" $run_train "$manifest" 09_08,09_09 $run_train 60 25,50 ""
if [ -n "$split" ] && want slow; then
  # the slow-walk recipe: tempo and mirrored copies, a 120-frame window, lr 3e-4; held out: new subjects
  # (the test clips are in the shared manifest, the training parts in the split data's)
  style_run slow "slow walk" "$split/MANIFEST.tsv" 91_10-train,91_27-train,104_35-train \
    "$manifest" 07_04,07_05,08_04 91_10,91_27,104_35 120 50,100,200 \
    "--tempo 0.8,1,1.25 --mirror 1 --window 120 --lr 3e-4" || true
fi
echo "summary: $summary"
