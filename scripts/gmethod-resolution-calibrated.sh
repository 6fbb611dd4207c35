#!/bin/sh
# The G-method resolution study under calibration (issue 26, docs/gmethod-study.md "Under
# calibration"): C-8 loaded by curved jaws of 1.5 R (the report's load model) at four particle
# sizes, the material calibrated anew at each (P_max of C-8 = 5448.4 N, E = 3.66 GPa, nu = 0.28,
# 2 %) on a UCS cylinder of the same particles:
#   level 0, 1, 2   uniform packings data/scenes/ccnbd-c8-level{0,1,2}.toml with jaws, calibrated
#                   here (the UCS cylinder ucs-coarse.toml scaled with the particle radius, so
#                   that it holds as many particles: R = 10 mm x r / 0.845 mm, L = 4 R)
#   paper           the paper's 0.35-0.39 mm particles where the crack runs, 1.5 x outside, the
#                   band carved from the uniform packing (ccnbd-c8-paper-band-ratio15-carved.toml,
#                   the design shown within 2 % of the uniform scene, docs/dem-calibration.md
#                   Sect. 3) with jaws, calibrated here from START (the band's factors by default);
#                   its UCS cylinder has the fine radii
#   band            the report's scene data/scenes/ccnbd-c8-coarse-jaws.toml with the shipped
#                   material data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml
# then `ccnbd gmethod-study` on the calibrated scenes, SEEDS seeds each (default 5), K_IC with
# E = 3.66 GPa and nu = 0.28 (the targets, reached to 2 % at every level). Finished steps are
# reused. Run from anywhere:
#   scripts/gmethod-resolution-calibrated.sh [BUILD_DIR] [OUT_DIR] [SEEDS] [LEVELS] [SCENES_ONLY]
# LEVELS: any of 0 1 2 paper (default "0 1 2"); SCENES_ONLY=1 runs the study on those levels only
# (no band level). START: extra `dem calibrate` options, e.g. the initial factors.
set -e
cd "$(dirname "$0")/.."
root=$(pwd)
build=${1:-build}
out=${2:-out/gmethod-study-calibrated}
seeds=${3:-5}
levels=${4:-"0 1 2"}
only=${5:-0}
mkdir -p "$out"
scenes=""
for L in $levels; do
  src=data/scenes/ccnbd-c8-level$L.toml
  [ "$L" = paper ] && src=data/scenes/ccnbd-c8-paper-band-ratio15-carved.toml
  rmin=$(sed -n 's/^radius_min = \([0-9.e-]*\).*/\1/p' $src)
  rmax=$(sed -n 's/^radius_max = \([0-9.e-]*\).*/\1/p' $src)
  jaws=$out/level$L-jaws.toml
  ucs=$out/ucs-level$L.toml
  { cat $src; printf '\n[platen]\njaw_radius_ratio = 1.5\n[scene]\nspecimens = %s/data/dazhou-ccnbd.csv\n' "$root"; } > $jaws
  python3 - "$rmin" "$rmax" > $ucs <<'PY'
import sys
rmin, rmax = float(sys.argv[1]), float(sys.argv[2])
s = 0.5 * (rmin + rmax) / 0.845e-3
print("# ucs-coarse.toml scaled by %.4g with the particle radius (same particle count)" % s)
print(open("data/scenes/ucs-coarse.toml").read())
print("[scene]\nradius = %.6g\nthickness = %.6g\n[particle]\nradius_min = %.6g\nradius_max = %.6g"
      % (10e-3 * s, 40e-3 * s, rmin, rmax))
print("[platen]\nstep_displacement = %.6g" % (5e-8 * s))
PY
  if [ ! -f "$out/cal-level$L/calibrated_scene_strength.toml" ]; then
    "$build/cli/ccnbd" --quiet dem calibrate --strength-scene $jaws --target-pmax-from-specimen \
      --modulus-scene $ucs --reference data/reference-kic.csv --target-nu 0.28 \
      --out "$out/cal-level$L" --tolerance 0.02 --max-iterations 8 --threads 2 \
      --material-out "$out/cal-level$L/material.toml" ${START:-}
  fi
  cp "$out/cal-level$L/calibrated_scene_strength.toml" "$out/ccnbd-c8-level$L-jaws-calibrated.toml"
  scenes="$scenes $out/ccnbd-c8-level$L-jaws-calibrated.toml"
done
band=$out/ccnbd-c8-coarse-jaws-calibrated.toml
[ "$only" = 1 ] && band=""
[ -n "$band" ] && { cat data/scenes/ccnbd-c8-coarse-jaws.toml; sed -n '/^\[particle\]/,$p' data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml;
  printf '\n[scene]\nspecimens = %s/data/dazhou-ccnbd.csv\n' "$root"; } > $band
"$build/cli/ccnbd" --quiet gmethod-study $scenes $band --out "$out/study" --E 3.66 --nu 0.28 \
  --seeds "$seeds" --seeded-levels 4 --threads 2
