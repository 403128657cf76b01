#!/usr/bin/env bash
# cli_docs_test.sh MOTIONGEN_BINARY DOCS_CLI_MD
#
# Every long option that `motiongen ... --help` lists, for every subcommand
# (found by walking the "Subcommands:" lists of the help output), must be
# documented in docs/cli.md: in the section whose heading is `motiongen
# <command>` when there is one, else anywhere in the file. --help and
# --version (on every command) need only appear once. Prints each missing
# option as "docs/cli.md: missing <command> --option"; exit 1 if any is
# missing, 2 on usage errors.
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 MOTIONGEN_BINARY DOCS_CLI_MD" >&2
  exit 2
fi
mg=$1
doc=$2
[ -x "$mg" ] || { echo "$0: not an executable: $mg" >&2; exit 2; }
[ -f "$doc" ] || { echo "$0: no such file: $doc" >&2; exit 2; }

missing=0
checked=0

# The lines of the section of DOC headed `motiongen <command>` (up to the next
# heading of the same or a higher level); empty when there is no such heading.
section_of() {
  awk -v want="\`motiongen $1\`" '
    /^#+ / {
      level = index($0, " ") - 1
      if (inside && level <= start) inside = 0
      if (!inside && index($0, want) > 0) { inside = 1; start = level; next }
    }
    inside { print }
  ' "$doc"
}

# True when TEXT documents OPTION: `--name` (or after "," or a space inside
# backticks), not followed by more of an option name.
documents() {
  grep -qE -- "[\`, ]$2([^a-z0-9-]|\$)" <<<"$1"
}

# Long options of one help text: the first column of the "Options:" lines.
long_options() {
  awk '
    /^Options:/ { opts = 1; next }
    /^[A-Za-z]/ { opts = 0 }
    opts && /^  -/ {
      n = split($1, names, ",")
      for (i = 1; i <= n; i++) {
        name = names[i]
        sub(/\{.*/, "", name)
        if (name ~ /^--[a-z0-9][a-z0-9-]*$/) print name
      }
    }
  '
}

# Subcommand names of one help text.
subcommands() {
  awk '
    /^Subcommands:/ { subs = 1; next }
    /^[A-Za-z]/ { subs = 0 }
    subs && /^  [a-z][a-z0-9-]* / { print $1 }
  '
}

whole=$(cat "$doc")
for global in --help --version; do
  if ! documents "$whole" "$global"; then
    echo "docs/cli.md: missing motiongen $global"
    missing=$((missing + 1))
  fi
done

walk() {
  local help
  # shellcheck disable=SC2068
  if ! help=$("$mg" $@ --help 2>&1); then
    echo "$0: '$mg $* --help' failed" >&2
    missing=$((missing + 1))
    return
  fi
  local command="$*"
  if [ -n "$command" ]; then
    local text
    text=$(section_of "$command")
    [ -n "$text" ] || text=$whole
    local option
    for option in $(long_options <<<"$help"); do
      [ "$option" = --help ] || [ "$option" = --version ] && continue
      checked=$((checked + 1))
      if ! documents "$text" "$option"; then
        echo "docs/cli.md: missing $command $option"
        missing=$((missing + 1))
      fi
    done
  fi
  local sub
  for sub in $(subcommands <<<"$help"); do
    # shellcheck disable=SC2068
    walk $@ "$sub"
  done
}

walk
if [ "$missing" -gt 0 ]; then
  echo "$missing option(s) of motiongen --help not documented in $doc" >&2
  exit 1
fi
echo "all $checked options of motiongen --help are documented in $doc"
exit 0
