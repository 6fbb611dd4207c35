#!/bin/sh
# Quasi-static check of a DEM scene (issue 4, docs/dem-model.md Sect. 10): runs the scene at its
# platen speed v and at v/2, v/4 (speed factors, default "1 0.5 0.25"; step displacement x f,
# ramp and step limit / f, no snapshots, no checkpoints, stop at 90 % post-peak, which does not
# change P_max), one thread each, at most two at a time, and writes OUT_DIR/quasistatic.csv
# (one row per speed) and OUT_DIR/quasistatic.md (the table of docs/dem-model.md Sect. 10):
# P_max, approach at the peak, steps, wall time, E_d/E_w at the peak, the AE fraction in the
# ligament band, and the change of P_max from the next faster speed (issue: |change| < 2 %).
#   scripts/dem-quasistatic.sh [BUILD_DIR] [SCENE] [OUT_DIR] [FACTORS] [extra section.key=value ...]
# defaults: build, data/scenes/ccnbd-c8-coarse.toml, /tmp/dem-quasistatic, "1 0.5 0.25".
# Extra arguments override scene keys in every variant, e.g. time.damping=0.8. A variant whose
# OUT_DIR/vF/summary.json exists is not run again (delete the folder to rerun it).
# DEM_RUN=PATH (e.g. BUILD_DIR/bench/dem_run) runs the scenes with that program instead of
# BUILD_DIR/cli/ccnbd (the same run_scene, without waiting for the FEM build).
set -e
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
scene=${2:-$root/data/scenes/ccnbd-c8-coarse.toml}
out=${3:-/tmp/dem-quasistatic}
factors=${4:-1 0.5 0.25}
[ $# -ge 4 ] && shift 4 || shift $#
overrides="$*"
ccnbd="$build/cli/ccnbd"
if [ -n "$DEM_RUN" ]; then
  [ -x "$DEM_RUN" ] || { echo "dem-quasistatic: DEM_RUN=$DEM_RUN is not an executable" >&2; exit 2; }
else
  [ -x "$ccnbd" ] || { echo "dem-quasistatic: no executable $ccnbd (build the ccnbd target)" >&2; exit 2; }
fi
[ -f "$scene" ] || { echo "dem-quasistatic: no scene file $scene" >&2; exit 2; }
mkdir -p "$out"
scene_dir=$(cd "$(dirname "$scene")" && pwd)
get() { sed -n "s/^$1 *= *\([^ #]*\).*/\1/p" "$scene" | head -n 1 | tr -d "\"'"; }
v=$(get step_displacement)
ramp=$(get ramp_steps)
steps=$(get max_steps)
specimens=$(get specimens)
: "${v:?scene has no platen.step_displacement}"
# The scene at speed factor $1 into file $2: platen keys scaled, run keys for a peak-only run,
# specimen path absolute, then the overrides (section.key=value) replace or add keys.
variant() {
  awk -v f="$1" -v v="$v" -v ramp="${ramp:-500}" -v steps="${steps:-200000}" \
      -v spec="$scene_dir/${specimens:-../dazhou-ccnbd.csv}" -v ov="$overrides" '
    BEGIN {
      ov = ov " platen.step_displacement=" sprintf("%.6g", v * f) \
              " platen.ramp_steps=" int(ramp / f + 0.5) " run.max_steps=" int(steps / f + 0.5) \
              " run.snapshots=no run.checkpoint_interval=1000000000 run.stop_force_fraction=0.9"
      n = split(ov, a, " ")
      for (k = 1; k <= n; ++k) {
        if (a[k] == "") continue
        split(a[k], kv, "="); split(kv[1], sn, ".")
        val[sn[1] "." sn[2]] = kv[2]; key[sn[1] "." sn[2]] = sn[2]; secs[sn[1]] = 1
      }
    }
    function flush(s,   q) { for (q in val) if (index(q, s ".") == 1 && !(q in done)) { print key[q] " = " val[q]; done[q] = 1 } }
    /^\[/ { if (sec != "") flush(sec); sec = substr($0, 2, index($0, "]") - 2); print; next }
    /^[A-Za-z_]+ *=/ {
      name = $1; sub(/=.*/, "", name); gsub(/ /, "", name)
      if ((sec "." name) in val) { print name " = " val[sec "." name]; done[sec "." name] = 1; next }
      if (sec == "scene" && name == "specimens") { print "specimens = \"" spec "\""; next }
    }
    { print }
    END {
      if (sec != "") flush(sec)
      for (s in secs) { miss = 0; for (q in val) if (index(q, s ".") == 1 && !(q in done)) miss = 1
                        if (miss) { print "[" s "]"; flush(s) } }
    }' "$scene" > "$2"
}
names=""
for f in $factors; do
  name="v$f"
  variant "$f" "$out/$name.toml"
  names="$names $name"
done
# At most two runs at a time (one thread each).
running=0
pids=""
for name in $names; do
  if [ $running -ge 2 ]; then
    set -- $pids; wait "$1"; shift; pids="$*"; running=$((running - 1))
  fi
  if [ -f "$out/$name/summary.json" ]; then
    echo "dem-quasistatic: $name: reusing $out/$name (delete it to rerun)" >&2
    continue
  fi
  echo "dem-quasistatic: $name" >&2
  if [ -n "$DEM_RUN" ]; then
    nice "$DEM_RUN" "$out/$name.toml" "$out/$name" 1 > "$out/$name.log" 2>&1 &
  else
    nice "$ccnbd" -q dem run "$out/$name.toml" --out "$out/$name" --threads 1 > "$out/$name.log" 2>&1 &
  fi
  pids="$pids $!"
  running=$((running + 1))
done
status=0
for p in $pids; do wait "$p" || status=1; done
[ $status -eq 0 ] || { echo "dem-quasistatic: a run failed, see $out/*.log" >&2; exit 1; }
key() { sed -n "s/^ *\"$1\": *\([-0-9.eE+]*\).*/\1/p" "$out/$2/summary.json" | head -n 1; }
# E_d / E_w in the energy.csv row of the largest force (columns: force_N 3, E_w_J 4, E_d_J 9).
damping_share() {
  awk -F, 'NR > 1 && $3 > f { f = $3; s = ($4 > 0 ? $9 / $4 : 0) } END { printf "%.3f", s }' \
      "$out/$1/energy.csv"
}
csv="$out/quasistatic.csv"
echo "speed_factor,step_displacement_m,platen_speed_m_per_s,mean_speed_to_peak_m_per_s,peak_force_N,displacement_at_peak_m,steps,wall_s,damping_share_at_peak,fraction_in_band_at_peak,change_from_faster_percent" > "$csv.tmp"
prev=""
for f in $factors; do
  name="v$f"
  pf=$(key peak_force_N "$name")
  dt=$(key time_step_s "$name")
  change=$(awk -v a="$prev" -v b="$pf" 'BEGIN { if (a == "") print ""; else printf "%.2f", (b - a) / a * 100 }')
  awk -v f="$f" -v v="$v" -v dt="$dt" -v pf="$pf" -v up="$(key displacement_at_peak_m "$name")" \
      -v ms="$(key mean_speed_to_peak_m_per_s "$name")" \
      -v st="$(key steps "$name")" -v w="$(key wall_seconds "$name")" -v ed="$(damping_share "$name")" \
      -v band="$(key fraction_in_band_at_peak "$name")" -v ch="$change" \
      'BEGIN { printf "%s,%.6g,%.4g,%s,%.1f,%.6g,%d,%.0f,%s,%.3f,%s\n", f, v * f, v * f / dt, (ms == "" ? "" : sprintf("%.4g", ms)), pf, up, st, w, ed, band, ch }' >> "$csv.tmp"
  prev=$pf
done
mv "$csv.tmp" "$csv"
md="$out/quasistatic.md"
{
  echo "| speed | step displacement [m] | set platen speed [m/s] | mean speed to peak [m/s] | P_max [N] | approach at peak [mm] | steps | wall [s] | E_d/E_w at peak | AE in band at peak | change of P_max |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F, 'NR > 1 { printf "| v x %s | %s | %.3g | %s | %.0f | %.3f | %d | %s | %s | %s | %s |\n", $1, $2, $3, ($4 == "" ? "-" : sprintf("%.3g", $4)), $5, $6 * 1000, $7, $8, $9, $10, ($11 == "" ? "-" : sprintf("%+.2f %%", $11)) }' "$csv"
} > "$md"
cat "$md"
awk -F, 'NR > 2 { last = $11 } END { if (last != "") printf "last halving: %+.2f %% (quasi-static: |change| < 2 %%)\n", last }' "$csv"
