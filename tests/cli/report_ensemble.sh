#!/bin/bash
# ccnbd report as an MPI ensemble (issue 27): under mpirun -np 2 the ranks share out the
# specimens (each one's stages on its rank: DEM on its threads, FEM rank-local), rank 0 assembles
# the report from the cache; its cells equal those of one process. Two Dazhou specimens, the
# G-method on the tiny scene (one seed) and the FEM on its critical front at a coarse mesh.
# Usage: report_ensemble.sh CCNBD MPIRUN WORKDIR DATA TINY_SCENE CHECK_REPORT PYTHON3
set -euo pipefail
ccnbd=$1 mpirun=$2 work=$3 data=$4 scene=$5 check=$6 python=$7
rm -rf "$work" && mkdir -p "$work" && cd "$work"
grep -v '^C-12\|^C-35' "$data/dazhou-ccnbd.csv" > two.csv
args=(report --specimens two.csv --reference "$data/reference-kic.csv"
      --isrm-validity "$data/isrm-ccnbd-validity.csv" --methods isrm,g_method,fem_curved
      --dem-scene "$scene" --dem-material none --dem-seeds 1 --curved-set mesh.h_front=1.5e-3
      --curved-set mesh.h_global=8e-3 --threads 1 --no-png)
"$ccnbd" -q "${args[@]}" --jobs 1 -o np1
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$ccnbd" "${args[@]}" -o np2 2> np2.log
grep -q "report stages: member 1 of 2 on rank 1 of 2" np2.log ||
  { echo "rank 1 ran no specimen"; cat np2.log; exit 1; }
grep -q "wrote np2/report.html" np2.log || { echo "no report from rank 0"; exit 1; }
[ "$(grep -c 'wrote np2/report.html' np2.log)" = 1 ] || { echo "more than one report"; exit 1; }
"$python" "$check" --same np1 np2
