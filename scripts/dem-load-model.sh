#!/bin/sh
# Load models of the DEM CCNBD test on the calibrated material (issue 26, docs/dem-calibration.md
# Sect. 1, "Load model by measurement"): C-8 on the report's coarse band packing with the
# micro-parameters of data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml, loaded by
#   jaws   curved jaws of 1.5 R (data/scenes/ccnbd-c8-coarse-jaws.toml, the calibration scene)
#   flat   rigid flat walls on the round disc (data/scenes/ccnbd-c8-coarse.toml, ISRM and paper)
#   soft   rigid flat walls with the platen spring of Table 2 (platen.stiffness_factor =
#          1 / the calibration's modulus factor: the contact spring before calibration)
#   seat   rigid flat walls with a seating layer: bonds within 2 mm of a platen do not break
#          (platen.unbreakable_depth = 2e-3)
# each with SEEDS packings (default 5: seeds 8..12), every run put through the G-method with the
# calibrated material's own E and nu; then scripts/dem-load-model-summary.py writes the table.
#   [MATERIAL=FILE] scripts/dem-load-model.sh [BUILD_DIR] [OUT_DIR] [SEEDS] [MODELS]
set -e
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/dem-load-model}
seeds=${3:-5}
models=${4:-"jaws flat soft seat"}
mat=${MATERIAL:-data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml}
E=$(sed -n 's/^reached_youngs_modulus = //p' $mat)
nu=$(sed -n 's/^reached_poisson_ratio = //p' $mat)
EGPa=$(python3 -c "print($E/1e9)")
# The modulus factor of the calibration: the calibrated contact modulus over the scene's own.
kfac=$(python3 -c "import re;t=open('$mat').read();print(2.5e9/float(re.search(r'\[particle\]\nyoungs_modulus = (\S+)',t).group(1)))")
mkdir -p "$out"
for model in $models; do
  case $model in
    jaws) base=data/scenes/ccnbd-c8-coarse-jaws.toml; extra="" ;;
    flat) base=data/scenes/ccnbd-c8-coarse.toml; extra="" ;;
    soft) base=data/scenes/ccnbd-c8-coarse.toml; extra="[platen]
stiffness_factor = $kfac" ;;
    seat) base=data/scenes/ccnbd-c8-coarse.toml; extra="[platen]
unbreakable_depth = 2e-3" ;;
    *) echo "dem-load-model: unknown model '$model' (jaws, flat, soft, seat)" >&2; exit 2 ;;
  esac
  i=0
  while [ $i -lt "$seeds" ]; do
    seed=$((8 + i))
    run="$out/$model-s$seed"
    if [ ! -f "$run/summary.json" ]; then
      scene="$out/$model-s$seed.toml"
      { cat "$base"; echo; sed -n '/^\[particle\]/,$p' $mat; echo "$extra";
        echo "[scene]"; echo "specimens = $(pwd)/data/dazhou-ccnbd.csv"; echo "seed = $seed";
        echo "[run]"; echo "snapshots = no"; } > "$scene"
      "$build/cli/ccnbd" --quiet dem run "$scene" --out "$run" --threads 2
    fi
    "$build/cli/ccnbd" --quiet gmethod "$run" --E "$EGPa" --nu "$nu" > /dev/null
    i=$((i + 1))
  done
done
python3 scripts/dem-load-model-summary.py "$out" $models
