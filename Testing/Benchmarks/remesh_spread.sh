#!/bin/bash
# How far a UGAWG case's figures move when one remesher option changes by
# 1e-4: the worst quality and the longest edge are the figures of one tet and
# one edge, and a tiny change reorders the operations. Judge a remesher change
# on this spread, not on one run (Documentation/Benchmarks.md).
#
# usage: remesh_spread.sh <BenchRemesh> <case> <mesh> [adaptations]
#   e.g. Testing/Benchmarks/remesh_spread.sh build/bin/BenchRemesh polar-2 Data/cube-linear-00.mesh
# PARAADAPT_REMESH, if set, is prepended to every run's overrides (the change
# under study). Prints one row per setting and how many meet the issue's goals
# (>= 98.5 % unit edges, lengths in [0.45, 1.80], worst quality >= 0.5).
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,11p' "$0"
  exit 2
fi
bench=$1
case=$2
mesh=$3
adaptations=${4:-6}
base=${PARAADAPT_REMESH:-}
settings=("" "insertionDistance=0.6001" "insertionDistance=0.5999" "insertionDistance=0.6002"
  "swapQuality=0.8001")
printf '%-28s %9s %8s %8s %8s %s\n' "setting" "unit %" "min len" "max len" "min q" "goals"
met=0
for setting in "${settings[@]}"; do
  overrides=$base
  if [ -n "$setting" ]; then
    overrides=${overrides:+$overrides,}$setting
  fi
  # The final mesh's unrounded figures (BenchRemesh's "exact:" line): the goals
  # are judged on them, not on the table's rounding (0.4997 prints as 0.500).
  row=$(PARAADAPT_REMESH="$overrides" "$bench" "$case" "$mesh" "$adaptations" |
    awk '$1 == "exact:" { print $3, $6, $7, $10 }')
  if [ -z "$row" ]; then
    echo "no result for '${setting:-defaults}'" >&2
    exit 1
  fi
  read -r unit low high quality <<<"$row"
  ok=$(awk -v u="$unit" -v q="$quality" -v lo="$low" -v hi="$high" \
    'BEGIN { print (u >= 98.5 && q >= 0.5 && lo >= 0.45 && hi <= 1.80) ? "yes" : "no" }')
  if [ "$ok" = yes ]; then
    met=$((met + 1))
  fi
  printf '%-28s %9.2f %8.3f %8.3f %8.4f %s\n' "${setting:-defaults}" "$unit" "$low" "$high" "$quality" "$ok"
done
echo "$met of ${#settings[@]} settings meet the goals"
