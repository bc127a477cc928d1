#!/usr/bin/env bash
# The README's first command: install what is missing (Debian packages only),
# configure and build in Release, then run the main job (a parallel
# adaptation) on 2 MPI ranks.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${PARAADAPT_BUILD_DIR:-build}"

bash scripts/install-deps.sh
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"

plugin="$build/lib/paraview-5.11/plugins/ParaAdapt/ParaAdapt.so"
mkdir -p "$build/main"
# Transparent huge pages for glibc's large blocks: the filters' big arrays
# then fault in 2 MB at a time (README, "Huge pages").
export GLIBC_TUNABLES=glibc.malloc.hugetlb=1
# The parallel adaptation of the Pragmatic cube (49 k tets) to the UGAWG
# cube-linear metric at complexity 30 000 (about 340 k tets), on 2 ranks.
mpiexec --allow-run-as-root --oversubscribe -x GLIBC_TUNABLES -n 2 \
  pvbatch scripts/paraadapt_main.py --plugin "$plugin" \
  --input Data/pragmatic-cube-linear.meshb --metric cube-linear --complexity 30000 \
  --output "$build/main/cube-linear-adapted.pvtu" --overwrite
