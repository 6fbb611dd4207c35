#!/bin/sh
# Calibration of the Table 2 material on the coarse scenes (issue 5, docs/dem-calibration.md):
# P_max of C-8 (Pmax_N of data/dazhou-ccnbd.csv) on data/scenes/ccnbd-c8-coarse.toml and E of
# the UCS cylinder (dem_E_ucs of data/reference-kic.csv) on data/scenes/ucs-coarse.toml.
# Iteration 1 is Table 2 unchanged.
#   scripts/dem-calibrate.sh [BUILD_DIR] [OUT_DIR] [extra ccnbd dem calibrate options]
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/dem-calibration}
[ $# -ge 2 ] && shift 2 || shift $#
exec "$build/cli/ccnbd" dem calibrate \
  --strength-scene "$root/data/scenes/ccnbd-c8-coarse.toml" --target-pmax-from-specimen \
  --modulus-scene "$root/data/scenes/ucs-coarse.toml" --reference "$root/data/reference-kic.csv" \
  --out "$out" --tolerance 0.02 --max-iterations 6 --threads 1 "$@"
