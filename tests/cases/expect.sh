#!/usr/bin/env bash
# One command-line check that fails by its exit status, never by a regular expression alone:
#   expect.sh STATUS REGEX COMMAND [ARGS...]
# runs COMMAND, and passes only if it exits with STATUS and its output (stdout and stderr
# together) matches the extended regular expression REGEX ('' for none). On failure it prints
# the output and what was expected, and exits 1.
set -uo pipefail
want=$1
regex=$2
shift 2
out=$("$@" 2>&1)
got=$?
fail() {
  printf '%s\n' "$out"
  echo "FAILED: $*"
  exit 1
}
[ "$got" -eq "$want" ] || fail "exit status $got, expected $want: $*"
if [ -n "$regex" ]; then
  # a here-string, not a pipe: grep -q may exit at the first match, and with pipefail the writer's
  # SIGPIPE would fail the check
  grep -Eq -- "$regex" <<<"$out" || fail "no line matches /$regex/"
fi
echo "expect: passed (exit status $got)"
