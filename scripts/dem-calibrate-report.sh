#!/bin/sh
# The report's calibrated DEM material (issue 26, docs/dem-calibration.md Sect. 1): P_max of C-8
# (Pmax_N of data/dazhou-ccnbd.csv) on the report's scene data/scenes/ccnbd-c8-coarse-jaws.toml,
# E (dem_E_ucs of data/reference-kic.csv, 3.66 GPa) and nu = 0.28 (the paper's UCS test, Sect. 4.1)
# on data/scenes/ucs-coarse.toml, all to 2 %; P_max is the mean over 5 packing seeds (8-12, the
# seeds of the report's cell); writes the material file that `ccnbd report` uses. The start
# factors are those of the one-seed calibration (seed 8 alone: strength 1.585, modulus 3.943,
# ratio 3.913 in 5 iterations from Table 2, docs/dem-calibration.md Sect. 1) with the strength
# scaled by 5448.4 N over its 5-seed mean 5739.0 N (P_max ~ strength factor).
# Run from the repository root (the file records the scenes' paths as given):
#   scripts/dem-calibrate-report.sh [BUILD_DIR] [OUT_DIR]
set -e
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/dem-calibration-report}
exec "$build/cli/ccnbd" dem calibrate \
  --strength-scene data/scenes/ccnbd-c8-coarse-jaws.toml --target-pmax-from-specimen \
  --modulus-scene data/scenes/ucs-coarse.toml --reference data/reference-kic.csv --target-nu 0.28 \
  --out "$out" --tolerance 0.02 --max-iterations 8 --threads 2 --seeds 5 \
  --start-strength 1.5047 --start-modulus 3.9431 --start-ratio 3.9128 \
  --material-out data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml
