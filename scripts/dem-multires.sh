#!/bin/sh
# Multi-resolution packing against the uniform one (issue 5, docs/dem-calibration.md Sect. 3):
# G-method studies of a band packing and the uniform packing of its band's particle size, the same
# SEEDS seeds on each side, then scripts/check-multires.py on each pair: the 95 % confidence
# interval of the difference of the mean P_max and of the mean K_IC must lie within +-2 %.
#   level1-ratio15 (default): ccnbd-c8-level1-band14-ratio15.toml (1.20-1.34 mm in |y| < 14 mm
#            = 11 fine radii, 1.80-2.01 mm = 1.5 x outside) against ccnbd-c8-level1.toml
#            (1.20-1.34 mm everywhere); docs: SEEDS = 300;
#   with CARVED=1 instead, the paired designs (band carved from the uniform packing of the same
#   seed, packing.band_source = uniform; check-multires.py --paired on the runs table):
#   level1-carved: ccnbd-c8-level1-band14-ratio15-carved.toml (the 1.5 x design) against
#            ccnbd-c8-level1.toml; docs: seeds 28-187 after a pilot of 8-27;
#   level1-paper-carved: ccnbd-c8-level1-band-paper-carved.toml (the 2.3 x paper design);
#   with ALL=1 also
#   level1-graded: ccnbd-c8-level1-band14-graded.toml (the same band, 1.80-2.01 mm = 1.5 x in
#            14 <= |y| < 24 mm, 2.76-3.08 mm = 2.3 x beyond: the level-1 check of
#            ccnbd-c8-paper-band-graded.toml) against ccnbd-c8-level1.toml; docs: 220;
#   level1-paper: ccnbd-c8-level1-band-paper.toml (the paper band's design in fine radii: the
#            same band, 2.76-3.08 mm = 2.3 x outside) against ccnbd-c8-level1.toml; docs: 60;
#   level1:  ccnbd-c8-level1-band.toml (1.20-1.34 mm in |y| < 6 mm, 1.80-2.01 mm outside)
#            against ccnbd-c8-level1.toml;
#   level3:  ccnbd-c8-coarse.toml, the report's scene (0.80-0.89 mm in |y| < 5 mm, 1.20-1.34 mm
#            outside) against ccnbd-c8-level3.toml (0.80-0.89 mm everywhere).
# Finished runs are reused (ccnbd gmethod-study), so SEEDS can be raised in steps; the runs of
# all pairs lie in OUT_DIR/runs (each pair's OUT_DIR/NAME/runs links there), so the uniform runs
# serve every level-1 pair. 300 seeds of the default pair: about 4 h on two cores.
#   scripts/dem-multires.sh [BUILD_DIR] [OUT_DIR] [SEEDS]      (SEEDS default 300; THREADS=2)
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/dem-multires}
seeds=${3:-300}
ref=$root/data/reference-kic.csv
E_GPa=$(awk -F, '$1 == "dem_E_ucs" { print $2 / 1e9 }' "$ref")
nu=$(awk -F, '$1 == "dem_nu_ucs" { print $2 }' "$ref")
s=$root/data/scenes
pairs="ccnbd-c8-level1:ccnbd-c8-level1-band14-ratio15:level1-ratio15"
if [ "${CARVED:-0}" = 1 ]; then
  pairs="ccnbd-c8-level1:ccnbd-c8-level1-band14-ratio15-carved:level1-carved"
  pairs="$pairs ccnbd-c8-level1:ccnbd-c8-level1-band-paper-carved:level1-paper-carved"
fi
if [ "${ALL:-0}" = 1 ]; then
  pairs="$pairs ccnbd-c8-level1:ccnbd-c8-level1-band14-graded:level1-graded"
  pairs="$pairs ccnbd-c8-level1:ccnbd-c8-level1-band-paper:level1-paper"
  pairs="$pairs ccnbd-c8-level1:ccnbd-c8-level1-band:level1 ccnbd-c8-level3:ccnbd-c8-coarse:level3"
fi
status=0
for pair in $pairs; do
  uniform=${pair%%:*}
  rest=${pair#*:}
  band=${rest%%:*}
  name=${rest#*:}
  mkdir -p "$out/runs" "$out/$name"
  [ -e "$out/$name/runs" ] || ln -s ../runs "$out/$name/runs"
  "$build/cli/ccnbd" gmethod-study "$s/$uniform.toml" "$s/$band.toml" --out "$out/$name" --E "$E_GPa" \
    --nu "$nu" --seeds "$seeds" --seeded-levels 2 --threads "${THREADS:-2}" --quiet
  case $band in
    *-carved) python3 "$root/scripts/check-multires.py" "$out/$name/study_runs.csv" "$uniform" "$band" \
                --paired || status=1 ;;
    *) python3 "$root/scripts/check-multires.py" "$out/$name/study_levels.csv" "$uniform" "$band" || status=1 ;;
  esac
done
exit $status
