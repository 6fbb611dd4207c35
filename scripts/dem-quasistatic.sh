#!/bin/sh
# Quasi-static check of a DEM scene (issue 4, docs/dem-model.md Sect. 10): runs the scene at its
# platen speed and at half of it (step displacement / 2, ramp and step limit x 2, no snapshots),
# one thread each, both at once, and prints P_max of both, the relative change (issue: < 2 %),
# and the damping share E_d / E_w at the peak.
#   scripts/dem-quasistatic.sh [BUILD_DIR] [SCENE] [OUT_DIR]
# defaults: build, data/scenes/ccnbd-c8-coarse.toml, /tmp/dem-quasistatic
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
scene=${2:-$root/data/scenes/ccnbd-c8-coarse.toml}
out=${3:-/tmp/dem-quasistatic}
mkdir -p "$out"
scene_dir=$(cd "$(dirname "$scene")" && pwd)
get() { sed -n "s/^$1 *= *\([^ #]*\).*/\1/p" "$scene" | head -n 1; }
v=$(get step_displacement)
ramp=$(get ramp_steps)
steps=$(get max_steps)
specimens=$(get specimens)
: "${v:?scene has no platen.step_displacement}"
# The same scene with absolute specimen path and no snapshots, at speed factor $1, into $2.
variant() {
  awk -v f="$1" -v v="$v" -v ramp="${ramp:-500}" -v steps="${steps:-200000}" \
      -v spec="$scene_dir/${specimens:-../dazhou-ccnbd.csv}" '
    /^\[/ { sec = $0 }
    /^step_displacement *=/ { printf "step_displacement = %.6g\n", v * f; next }
    /^ramp_steps *=/        { printf "ramp_steps = %d\n", ramp / f; next }
    /^max_steps *=/         { printf "max_steps = %d\n", steps / f; next }
    /^specimens *=/         { print "specimens = " spec; next }
    /^snapshots *=/         { next }
    { print }
    END { print "[run]"; print "snapshots = no" }' "$scene" > "$2"
}
variant 1 "$out/full.toml"
variant 0.5 "$out/half.toml"
"$build/cli/ccnbd" -q dem run "$out/full.toml" --out "$out/full" --threads 1 > "$out/full.log" 2>&1 &
p1=$!
"$build/cli/ccnbd" -q dem run "$out/half.toml" --out "$out/half" --threads 1 > "$out/half.log" 2>&1
wait $p1
peak() { sed -n 's/^ *"peak_force_N": *\([-0-9.eE+]*\).*/\1/p' "$out/$1/summary.json"; }
# E_d / E_w in the energy.csv row of the largest force (columns: force_N 3, E_w_J 4, E_d_J 9).
damping_share() {
  awk -F, 'NR > 1 && $3 > f { f = $3; s = ($4 > 0 ? $9 / $4 : 0) } END { printf "%.3f", s }' \
      "$out/$1/energy.csv"
}
pf=$(peak full)
ph=$(peak half)
echo "speed        P_max_N        E_d/E_w_at_peak"
echo "v            $pf   $(damping_share full)"
echo "v/2          $ph   $(damping_share half)"
awk -v a="$pf" -v b="$ph" 'BEGIN { d = (b - a) / a * 100; printf "change of P_max: %+.2f %% (quasi-static: |change| < 2 %%)\n", d }'
