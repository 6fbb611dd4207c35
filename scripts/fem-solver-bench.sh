#!/bin/bash
# ML against PETSc GAMG, side by side in one run (issue 29; docs/fem-ystar.md "Solver backends").
#   scripts/fem-solver-bench.sh BUILD_DIR OUT_DIR
# Meshes: the C-8 eighth model at alpha = 0.55, at levels 0, 2 and 4 of the ystar mesh study
# (h_front = 0.5 mm / 1.3^L, h_global = 8 mm / 1.3^L; level 0 is the ystar default). At each level
# every variant solves the same mesh in its own process (bench/fem_solver_bench: P2, CG to
# ||r|| <= 1e-8 ||b||), the variants alternating, REPEAT rounds; then 2 MPI ranks at the finest
# level. Writes OUT_DIR/solver-backends.csv (one row per solve).
#   LEVELS="0 2 4"  REPEAT=2  NP2=1 (0: skip the 2-rank runs)
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}
ccnbd="$build/cli/ccnbd"; bench="$build/bench/fem_solver_bench"
levels=${LEVELS:-"0 2 4"}; repeat=${REPEAT:-2}
mkdir -p "$out"; csv="$out/solver-backends.csv"
# variant name | solver | PETSc options
variants=("ml|ml|" "gamg|gamg|" "gamg-plain|gamg|-pc_gamg_agg_nsmooths 0")
first=1
run() { # level np name solver opts
  local level=$1 np=$2 name=$3 solver=$4 opts=$5 args=() row
  [ "$first" = 1 ] && args+=(--header)
  [ -n "$opts" ] && args+=(--petsc "$opts")
  if [ "$np" = 1 ]; then
    row=$("$bench" "$out/level$level/ccnbd.msh" "$solver" "${args[@]}")
  else
    row=$(mpirun --allow-run-as-root --oversubscribe -np "$np" "$bench" "$out/level$level/ccnbd.msh" "$solver" "${args[@]}")
  fi
  if [ "$first" = 1 ]; then
    echo "level,variant,$(echo "$row" | head -1)" > "$csv.tmp"; row=$(echo "$row" | tail -1); first=0
  fi
  echo "$level,$name,$row" | tee -a "$csv.tmp" >&2
}
for L in $levels; do
  hf=$(python3 -c "print(0.5 / 1.3**$L)"); hg=$(python3 -c "print(8 / 1.3**$L)")
  "$ccnbd" -q mesh -s data/dazhou-ccnbd.csv --specimen C-8 --crack-length-alpha 0.55 \
    --h-front "$hf" --h-global "$hg" -o "$out/level$L" > /dev/null
  for r in $(seq "$repeat"); do
    for v in "${variants[@]}"; do IFS='|' read -r name solver opts <<< "$v"; run "$L" 1 "$name" "$solver" "$opts"; done
  done
done
if [ "${NP2:-1}" = 1 ]; then
  L=${levels##* }
  for v in "${variants[@]}"; do IFS='|' read -r name solver opts <<< "$v"; run "$L" 2 "$name" "$solver" "$opts"; done
fi
mv "$csv.tmp" "$csv"
echo "wrote $csv" >&2
