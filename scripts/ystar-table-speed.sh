#!/bin/bash
# The cost of ccnbd ystar-table at np 1 and np 2, side by side in one run on this machine: a
# subset of the table's grid (alpha0 = 0.05; alphaB = 0.30 and 1.04: 12 geometries, thin and
# thick) at the table's level, each rank count from scratch. Writes docs/ystar-table-speed.csv.
# Usage: scripts/ystar-table-speed.sh [CCNBD]   (default build/cli/ccnbd), from the repository root.
set -euo pipefail
ccnbd=${1:-build/cli/ccnbd}
work=$(mktemp -d)
args=(-q ystar-table --references none --held-out 0 --smooth-degree 1 --set table.n_alpha0=1 --set table.n_alphaB=2)
out=docs/ystar-table-speed.csv
echo "# ccnbd ystar-table on 12 geometries of the table's grid (alpha0 0.05, alphaB 0.30 and 1.04), np 1 and np 2 side by side; $(nproc) cores; $(date -u +%F); made by scripts/ystar-table-speed.sh" > "$out.tmp"
echo "ranks,geometries,wall_s,cpu_s_total,speedup_vs_np1" >> "$out.tmp"
w1=0
for np in 1 2; do
  t0=$(date +%s.%N)
  if [ "$np" = 1 ]; then "$ccnbd" "${args[@]}" -o "$work/np1" 2>/dev/null
  else mpirun --allow-run-as-root -np 2 "$ccnbd" "${args[@]}" -o "$work/np2" 2>/dev/null; fi
  t1=$(date +%s.%N)
  wall=$(echo "$t1 - $t0" | bc -l)
  cpu=$(python3 -c "import json,glob; print(round(sum(json.load(open(f))['cpu_s'] for f in glob.glob('$work/np$np/members/*.cost.json')),2))")
  [ "$np" = 1 ] && w1=$wall
  echo "$np,12,$(printf %.2f "$wall"),$cpu,$(printf %.3f "$(echo "$w1 / $wall" | bc -l)")" >> "$out.tmp"
done
diff <(grep -v '^# command:' "$work/np1/ystar_table.csv") <(grep -v '^# command:' "$work/np2/ystar_table.csv") && echo "np 1 and np 2 tables identical" >&2
mv "$out.tmp" "$out"
cat "$out"
rm -rf "$work"
