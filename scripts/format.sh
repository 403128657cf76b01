#!/usr/bin/env bash
# Formats every tracked C++ file with clang-format 14 and the root .clang-format.
# usage: scripts/format.sh          rewrite files in place
#        scripts/format.sh --check  change nothing; list unformatted files and exit 1 if any
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
format=$(command -v clang-format-14 || command -v clang-format) ||
  { echo "format: clang-format-14 is not installed (scripts/setup.sh installs it)" >&2; exit 2; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc')
else
  mapfile -t files < <(find src include tests bench fuzz -name '*.cpp' -o -name '*.h' | sort)
fi
if [ "${1:-}" = "--check" ]; then
  # One run over all files; clang-format names each file it would change.
  if ! out=$("$format" --dry-run -Werror "${files[@]}" 2>&1); then
    printf '%s\n' "$out" | sed -n 's/^\([^: ]*\):[0-9]*:[0-9]*: error:.*/\1/p' | sort -u |
      sed 's/^/format: not formatted (run scripts\/format.sh): /' >&2
    exit 1
  fi
  echo "format: ${#files[@]} files formatted"
else
  "$format" -i "${files[@]}"
fi
