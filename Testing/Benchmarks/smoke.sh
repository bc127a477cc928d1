#!/bin/bash
# Runs a benchmark command at a tiny size for ctest: it fails if the command
# fails or its output lacks the line that shows it ran to the end. No time
# is checked (benchmarks are run by hand, Documentation/Benchmarks.md); this
# keeps the documented commands working.
#
# usage: smoke.sh <extended regex the output must match> <command> [args...]
if [ $# -lt 2 ]; then
  echo "usage: $0 <regex> <command> [args...]" >&2
  exit 2
fi
regex=$1
shift
output=$("$@" 2>&1)
status=$?
printf '%s\n' "$output"
if [ $status -ne 0 ]; then
  echo "smoke.sh: the command exited with $status" >&2
  exit 1
fi
if ! grep -Eq -- "$regex" <<<"$output"; then
  echo "smoke.sh: no output line matches: $regex" >&2
  exit 1
fi
