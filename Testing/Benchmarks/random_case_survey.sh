#!/bin/bash
# The remesher's figures over many random cases (Testing/Kernel/RandomCases.h),
# each in its own metric, as a table: how a remesher change moves the cases
# that the UGAWG benchmarks do not cover (oblique metrics on turned, folded,
# L-shaped or one-layer boxes, regions, constrained patches, random options).
# Judge a change on seeds it was not tuned on as well (a second range).
#
# usage: random_case_survey.sh <KernelTestRemesherRandomCases> [first seed = 0] [cases = 300]
#   e.g. Testing/Benchmarks/random_case_survey.sh build/bin/KernelTestRemesherRandomCases 0 300
# Prints, for all cases and for the "full" ones (every operator on, at least 8
# passes, surface not frozen, metric not coarser than the mesh): the number
# of cases, the means of unit-edge %, longest edge and worst quality, and how
# many cases keep an edge over 3, a tet below 0.1 or 0.01, an edge below 0.2.
# The test itself must pass: a case that fails it prints no figures.
set -euo pipefail
if [ $# -lt 1 ]; then
  sed -n '2,14p' "$0"
  exit 2
fi
bench=$1
first=${2:-0}
cases=${3:-300}
PARAADAPT_RANDOM_REPORT=1 PARAADAPT_RANDOM_FIRST=$first PARAADAPT_RANDOM_CASES=$cases \
  "$bench" 2>/dev/null |
  awk -v first="$first" -v cases="$cases" '
    /^seed / { what = $0; next }
    /^  -> / {
      # "  -> N tets, unit U %, lengths A-B, min q Q"
      unit = $5; sub(/,$/, "", $8); split($8, len, "-"); q = $11
      full = what !~ / no / && what !~ /frozen/ && what !~ /coarse/
      if (match(what, /passes [0-9]+/)) full = full && substr(what, RSTART + 7, RLENGTH - 7) + 0 >= 8
      for (k = 0; k < 2; ++k) {
        if (k == 1 && !full) continue
        n[k]++; su[k] += unit; sl[k] += len[2]; sq[k] += q
        l3[k] += len[2] > 3; q1[k] += q < 0.1; q01[k] += q < 0.01; s02[k] += len[1] < 0.2
      }
    }
    END {
      printf "seeds %d-%d\n", first, first + cases - 1
      printf "%-5s %5s %8s %9s %8s %7s %7s %8s %8s\n", "cases", "n", "unit %", "longest", "worst q",
        "max>3", "q<0.1", "q<0.01", "min<0.2"
      for (k = 0; k < 2; ++k)
        if (n[k] > 0)
          printf "%-5s %5d %8.2f %9.2f %8.3f %7d %7d %8d %8d\n", k ? "full" : "all", n[k],
            su[k] / n[k], sl[k] / n[k], sq[k] / n[k], l3[k], q1[k], q01[k], s02[k]
    }'
