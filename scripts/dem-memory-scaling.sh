#!/bin/bash
# DEM memory and thread scaling (issue 28, item 3), a benchmark, not a test:
#  1. the peak resident set (GNU time's maxrss) of `ccnbd dem run` at the C-8 levels 1-3 and the
#     uniform paper resolution, for the packing and STEPS loading steps: bytes per particle
#     (with its bonds and contacts) from the slope between the resolutions;
#  2. threads 1, 2 and 4 (oversubscribed on a 2-core machine) on LEVEL for STEPS steps: the time
#     loop's wall, the speed-up against 1 thread, and the outputs compared byte for byte.
# Writes OUT/memory.csv and OUT/threads.csv and prints them.
# Usage: scripts/dem-memory-scaling.sh [OUT]   (env: CCNBD=build/cli/ccnbd STEPS=2000
#        LEVELS="level1 level2 level3 paper" LEVEL=level2)
set -euo pipefail
ccnbd=${CCNBD:-build/cli/ccnbd}
out=${1:-out/dem-memory-scaling}
steps=${STEPS:-2000}
levels=${LEVELS:-level1 level2 level3 paper}
level=${LEVEL:-level2}
mkdir -p "$out"
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$@"; }
echo "scene,particles,bonds,max_resident_set_kB,wall_s,bytes_per_particle_total" > "$out/memory.csv"
for l in $levels; do
  d="$out/mem-$l"
  /usr/bin/time -f "%M %e" -o "$d.time" "$ccnbd" -q dem run "data/scenes/ccnbd-c8-$l.toml" \
    --max-steps "$steps" --threads 2 -o "$d" > /dev/null
  read -r rss wall < "$d.time"
  n=$(field "$d/summary.json" particles) b=$(field "$d/summary.json" bonds)
  echo "ccnbd-c8-$l,$n,$b,$rss,$wall,$(python3 -c "print(round($rss*1024/$n))")" >> "$out/memory.csv"
done
echo "threads,loop_s,speed_up,identical_to_1_thread" > "$out/threads.csv"
for t in 1 2 4; do
  d="$out/threads-$t"
  "$ccnbd" -q dem run "data/scenes/ccnbd-c8-$level.toml" --max-steps "$steps" --threads "$t" \
    -o "$d" > /dev/null
  s=$(field "$d/summary.json" loop_seconds)
  [ "$t" = 1 ] && s1=$s
  same=yes
  for f in force_displacement.csv energy.csv ae_events.csv; do
    cmp -s "$out/threads-1/$f" "$d/$f" || same=no
  done
  echo "$t,$s,$(python3 -c "print(round($s1/$s, 3))"),$same" >> "$out/threads.csv"
done
cat "$out/memory.csv" "$out/threads.csv"
