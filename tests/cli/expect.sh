#!/usr/bin/env bash
# Runs a command and checks the CLI contract:
#   expect.sh RC STDOUT_REGEX STDERR_REGEX [--absent PATH] [--keeps PATH TEXT] [--json-has KEY=VALUE]... -- CMD...
# RC: the exit status; regexes are extended (grep -E), "-" matches anything, EMPTY (stderr) means no output.
# On a non-zero RC, stderr must be exactly one line. --absent: PATH must not
# exist afterwards; --keeps: PATH must still hold TEXT (nothing a user saved is lost).
set -u
rc_want=$1 out_re=$2 err_re=$3
shift 3
absent=() keeps_path="" keeps_text="" json=()
while [ "$1" != "--" ]; do
  case $1 in
    --absent) absent+=("$2"); shift 2 ;;
    --keeps) keeps_path=$2 keeps_text=$3; shift 3 ;;
    --json-has) json+=("$2"); shift 2 ;;
    *) echo "expect.sh: bad option $1"; exit 2 ;;
  esac
done
shift
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
cmd="$*"
fail() { echo "FAIL: $1"; echo "--- command: $cmd"; echo "--- stdout:"; head -c 2000 "$out"; echo "--- stderr:"; cat "$err"; exit 1; }
[ "$rc" = "$rc_want" ] || fail "exit status $rc, expected $rc_want"
[ "$out_re" = - ] || grep -Eq -- "$out_re" "$out" || fail "stdout does not match /$out_re/"
if [ "$err_re" = EMPTY ]; then [ ! -s "$err" ] || fail "stderr should be empty"
elif [ "$err_re" != - ]; then grep -Eq -- "$err_re" "$err" || fail "stderr does not match /$err_re/"; fi
if [ "$rc" != 0 ]; then
  [ "$(wc -l <"$err")" = 1 ] || fail "stderr should be exactly one line"
fi
for p in "${absent[@]}"; do
  [ ! -e "$p" ] || fail "$p should not exist"
  # (its own temporary, PATH.tmp-motiongen-PID: other tests write beside it at the same time)
  ls "$(dirname "$p")" | grep -qF -- "$(basename "$p").tmp-motiongen" && fail "a temporary file of $p was left"
done
if [ -n "$keeps_path" ]; then
  [ "$(cat "$keeps_path")" = "$keeps_text" ] || fail "$keeps_path was changed"
fi
for kv in "${json[@]}"; do
  key=${kv%%=*} val=${kv#*=}
  grep -Eq "\"$key\":$val[,}]" "$out" || fail "JSON lacks \"$key\":$val"
done
echo "ok"
