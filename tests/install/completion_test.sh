#!/usr/bin/env bash
# completion_test.sh COMPLETION APFIELD: sources the bash completion and checks what it offers
# for a few command lines, in a scratch folder holding a scenario, a PNG, a CSV and a folder.
set -euo pipefail
export LC_ALL=C
completion=$1
apfield=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$scratch"
mkdir results
touch lab.yaml notes.txt golden.png shard.csv

. "$completion"
failures=0
# expect "WANTED" WORD...: completing the last word of `apfield WORD...` offers exactly WANTED.
expect() {
  local wanted=$1
  shift
  COMP_WORDS=("$apfield" "$@")
  COMP_CWORD=$#
  _apfield
  local offered
  offered=$(printf '%s\n' "${COMPREPLY[@]}" | sort | tr '\n' ' ')
  if [[ "${offered% }" != "$wanted" ]]; then
    echo "apfield $*<TAB>: offered '${offered% }', wanted '$wanted'" >&2
    failures=$((failures + 1))
  fi
}

expect "render report" re
expect "basin" bas
expect "--figures --help --out --paper --style" report --
expect "--format --fps" animate --f
expect "lab.yaml results" render ""
expect "lab.yaml results" render --out results ""
expect "results" render lab.yaml --out ""
expect "golden.png results" compare ""
expect "lab.yaml results shard.csv" merge ""
expect "outcome time" basin lab.yaml --color ""
expect "" basin lab.yaml --grid ""
expect "golden.png results" compare --diff ""
[ "$failures" -eq 0 ]
