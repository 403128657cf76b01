#!/usr/bin/env bash
# Builds motiongen with sanitizers and runs tests under them.
# usage: scripts/sanitize.sh address|thread [--full]
#   address  ASan + UBSan (GCC), every finding fatal. Default: built without
#            libtorch in build-asan-core/, the tests of the parsers and the rest
#            of mocap, retargeting, DTW, features, the discriminator and the CLI (every
#            command but the generator's). --full: every test, torch ones
#            included, in build-asan/.
#   thread   TSan (clang, libomp with its Archer tool), in build-tsan/:
#            the multi-threaded code's tests (DTW, discriminator, features and
#            the torch-free eval protocols).
# A finding in any process (CLI tests run child processes too) is written to
# the build's sanitizer-logs/ and fails the run, whatever the test expected.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mode=${1:?usage: scripts/sanitize.sh address|thread [--full]}
full=${2:-}
data=${MOTIONGEN_DATA_DIR:+-DMOTIONGEN_DATA_DIR=$MOTIONGEN_DATA_DIR}
# -O1 with assertions on: quick to compile, and the checks stay in.
# Unity batches of the libraries' and the CLI's sources (tests stay one file
# per unit): the ASan build in about 60 % of the time.
flags=(-DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1" -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16)
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

case $mode in
  address)
    # Default: a build without libtorch (every test of the torch-free code and
    # of the CLI commands that do not load the generator); --full: everything.
    if [ "$full" = "--full" ]; then
      build=$root/build-asan
      generator=ON
    else
      build=$root/build-asan-core
      generator=OFF
    fi
    cmake -S "$root" -B "$build" -G Ninja "${flags[@]}" -DMOTIONGEN_SANITIZE=address \
      -DMOTIONGEN_WITH_GENERATOR=$generator -DMOTIONGEN_BUILD_BENCH=OFF -DMOTIONGEN_WITH_PYTHON=OFF "${launcher[@]}" $data >/dev/null
    if [ "$full" = "--full" ]; then
      targets=(all)
      # cli.reproduce_tiny, a whole reproduction (4 minutes in Release), takes
      # over 50 minutes under ASan; each command it runs has tests of its own.
      select=(-E '^cli[.]reproduce_tiny$')
    else
      targets=(motiongen mocap_tests retarget_tests dtw_tests features_tests discriminator_tests)
      # The recognition tests and the nested evaluation end to end run in
      # --full (and under TSan): building them under ASan would take CI past
      # its time budget.
      select=(-R '^(mocap|retarget|dtw|features|discriminator|cli)[.]' -E '^cli[.](eval_discriminator_nested|discriminator_train_auto_single_clip)$')
    fi
    ;;
  thread)
    build=$root/build-tsan
    CXX=clang++ cmake -S "$root" -B "$build" -G Ninja "${flags[@]}" -DMOTIONGEN_SANITIZE=thread \
      -DMOTIONGEN_WITH_GENERATOR=OFF -DMOTIONGEN_BUILD_BENCH=OFF -DMOTIONGEN_WITH_PYTHON=OFF "${launcher[@]}" $data >/dev/null
    targets=(dtw_tests features_tests discriminator_tests recognition_tests eval_tests)
    select=(-R '^(dtw|features|discriminator|recognition|eval)[.]')
    ;;
  *) echo "sanitize: unknown mode '$mode' (address or thread)" >&2; exit 2 ;;
esac

ninja -C "$build" "${targets[@]}"
logs=$build/sanitizer-logs
rm -rf "$logs" && mkdir -p "$logs"
supp=$root/scripts/sanitizer-suppressions
if [ "$mode" = thread ]; then
  export TSAN_OPTIONS="log_path=$logs/tsan:halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.txt"
  # libomp reports its synchronisation to TSan through the Archer tool.
  export OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so
else
  export ASAN_OPTIONS="log_path=$logs/asan:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.txt:print_suppressions=0"
  export UBSAN_OPTIONS="log_path=$logs/ubsan:print_stacktrace=1:halt_on_error=1"
fi
status=0
ctest --test-dir "$build" --output-on-failure -j2 --timeout 600 "${select[@]}" || status=1
if compgen -G "$logs/*" >/dev/null; then
  echo "sanitize ($mode): findings in $logs:" >&2
  for f in "$logs"/*; do echo "== $f" >&2; head -40 "$f" | cut -c1-300 >&2; done
  status=1
fi
[ $status -eq 0 ] && echo "sanitize ($mode${full:+ $full}): no findings"
exit $status
