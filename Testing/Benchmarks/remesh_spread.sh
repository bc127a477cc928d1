#!/bin/bash
# How far a UGAWG case's figures move when one remesher option changes by
# 1e-4: the worst quality and the longest edge are the figures of one tet and
# one edge, and a tiny change reorders the operations. Judge a remesher change
# on this spread, not on one run (Documentation/Benchmarks.md).
#
# usage: remesh_spread.sh [--wide] <BenchRemesh> <case> <mesh> [adaptations]
#   e.g. Testing/Benchmarks/remesh_spread.sh build/bin/BenchRemesh polar-2 Data/cube-linear-00.mesh
# PARAADAPT_REMESH, if set, is prepended to every run's overrides (the change
# under study). Prints one row per setting, how many meet the issue's goals
# (>= 98.5 % unit edges, lengths in [0.45, 1.80], worst quality >= 0.5), and
# the means over the rows. --wide runs the five settings three times: as is,
# then with splitOffset=0.0499 and with splitOffset=0.0501 before them (a
# PARAADAPT_REMESH that sets splitOffset overrides these). Five runs of
# polar-2 can show a change as a loss or a gain by chance; fifteen rarely do.
set -euo pipefail
bases=("")
if [ "${1:-}" = --wide ]; then
  bases=("" "splitOffset=0.0499" "splitOffset=0.0501")
  shift
fi
if [ $# -lt 3 ]; then
  sed -n '2,15p' "$0"
  exit 2
fi
bench=$1
case=$2
mesh=$3
adaptations=${4:-6}
user=${PARAADAPT_REMESH:-}
settings=("" "insertionDistance=0.6001" "insertionDistance=0.5999" "insertionDistance=0.6002"
  "swapQuality=0.8001")
printf '%-48s %9s %8s %8s %8s %s\n' "setting" "unit %" "min len" "max len" "min q" "goals"
met=0
runs=0
sums="0 0 0 0"
for wide in "${bases[@]}"; do
  for setting in "${settings[@]}"; do
    overrides=$wide
    for extra in "$user" "$setting"; do
      if [ -n "$extra" ]; then
        overrides=${overrides:+$overrides,}$extra
      fi
    done
    # The final mesh's unrounded figures (BenchRemesh's "exact:" line): the
    # goals are judged on them, not on the table's rounding (0.4997 prints as
    # 0.500).
    row=$(PARAADAPT_REMESH="$overrides" "$bench" "$case" "$mesh" "$adaptations" |
      awk '$1 == "exact:" { print $3, $6, $7, $10 }')
    if [ -z "$row" ]; then
      echo "no result for '${overrides:-defaults}'" >&2
      exit 1
    fi
    read -r unit low high quality <<<"$row"
    ok=$(awk -v u="$unit" -v q="$quality" -v lo="$low" -v hi="$high" \
      'BEGIN { print (u >= 98.5 && q >= 0.5 && lo >= 0.45 && hi <= 1.80) ? "yes" : "no" }')
    if [ "$ok" = yes ]; then
      met=$((met + 1))
    fi
    runs=$((runs + 1))
    sums=$(awk -v s="$sums" -v r="$row" 'BEGIN { split(s, a); split(r, b);
      printf "%.9g %.9g %.9g %.9g", a[1] + b[1], a[2] + b[2], a[3] + b[3], a[4] + b[4] }')
    label=$wide${wide:+${setting:+,}}$setting
    printf '%-48s %9.2f %8.3f %8.3f %8.4f %s\n' "${label:-defaults}" "$unit" "$low" "$high" "$quality" "$ok"
  done
done
read -r unit low high quality <<<"$sums"
awk -v n="$runs" -v u="$unit" -v lo="$low" -v hi="$high" -v q="$quality" \
  'BEGIN { printf "%-48s %9.2f %8.3f %8.3f %8.4f\n", "mean", u / n, lo / n, hi / n, q / n }'
echo "$met of $runs settings meet the goals"
