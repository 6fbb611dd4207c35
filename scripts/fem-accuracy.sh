#!/bin/bash
# Likely causes of the gap to Wang et al. 2013 (issue #10, docs/fem-ystar.md "Accuracy"): Y*_min of
# one specimen (5 crack lengths around the minimum, default mesh) with one input changed at a time.
# Usage: scripts/fem-accuracy.sh BUILD_DIR OUT_DIR [CASES...]; cases: default kerf1 kerf1.5 patch05
# patch2 nu020 mid (prints Y*_min of each definition).
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}; shift 2; spec=${SPECIMEN:-C-8}
cases=${*:-default kerf1 kerf1.5}
for c in $cases; do
  case $c in
    default) extra=() ;;
    kerf1)   extra=(--set mesh.kerf_width=1.0e-3) ;;
    kerf1.5) extra=(--set mesh.kerf_width=1.5e-3) ;;
    patch05) extra=(--set load.patch_scale=0.5) ;;
    patch2)  extra=(--set load.patch_scale=2) ;;
    nu020)   extra=(--set material.nu=0.20) ;;
    *) echo "unknown case $c"; exit 2 ;;
  esac
  "$build/cli/ccnbd" -q ystar -s data/dazhou-ccnbd.csv --specimen "$spec" -o "$out/$c" --no-vtu \
    --set ystar.n_alpha=5 --set ystar.alpha_min=0.46 --set ystar.alpha_max=0.60 "${extra[@]}" >/dev/null
  python3 -c "import json; j=json.load(open('$out/$c/ystar.json')); m=j['minima']; print('$c', ' '.join(f'{k} {m[k][\"ymin\"]:.5f}' for k in ('energy','mid','meanK')), 'alpha_m', round(j['alpha_m'],4), 'wall', round(j['wall_s'],1))"
done
