#!/bin/sh
# DEM speed (issue 5, docs/dem-calibration.md): particle-steps/s and bond-updates/s of the time
# loop on the uniform coarse C-8 packing (ccnbd-c8-level1.toml), 1000 steps from the start of loading, 1 and 2 threads.
#   scripts/dem-bench.sh [BUILD_DIR] [dem_bench options, e.g. --scene FILE --steps N]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[ $# -ge 1 ] && shift
cmake --build "$build" --target dem_bench
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} exec "$build/bench/dem_bench" --steps 1000 "$@"
