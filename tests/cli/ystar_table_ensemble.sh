#!/bin/bash
# ccnbd ystar-table as an ensemble: np 1 and np 2 give identical result files; a run stopped by
# --max-members and resumed, and a run killed (SIGKILL) mid-way and resumed, give the files of
# the uninterrupted run; resuming a finished run recomputes nothing.
# Usage: ystar_table_ensemble.sh CCNBD MPIRUN WORKDIR VALIDITY
set -euo pipefail
ccnbd=$1 mpirun=$2 work=$3 validity=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
args=(-q ystar-table --validity "$validity" --references none --held-out 2 --smooth-degree 1
      --set table.n_alpha0=2 --set table.n_alphaB=2 --set table.alpha1_step=0.4
      --set mesh.h_front=1.5e-3 --set mesh.h_global=0.02 --set ystar.n_alpha=4)
same() { # the result files of two runs: members, checks and the table (less its command line)
  for f in "$1"/members/*[0-9].json "$1"/checks/*[0-9].json; do
    cmp "$f" "$2/${f#$1/}" || { echo "differ: $f"; exit 1; }
  done
  for t in ystar_table.csv uv_table.csv held_out.csv; do
    diff <(grep -v '^# command:' "$1/$t") <(grep -v '^# command:' "$2/$t") || { echo "differ: $t"; exit 1; }
  done
}
"$ccnbd" "${args[@]}" -o np1 2>/dev/null
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$ccnbd" "${args[@]}" -o np2 2>/dev/null
grep -q '"mpi_ranks": 2' np2/members/*.cost.json
same np1 np2 && echo "np 1 = np 2"
set +e
"$ccnbd" "${args[@]}" -o parts --max-members 5 2>/dev/null; rc=$?
set -e
[ "$rc" = 3 ] || { echo "--max-members: exit $rc, expected 3"; exit 1; }
[ "$(ls parts/members/*[0-9].json | wc -l)" = 5 ] || { echo "expected 5 members"; exit 1; }
[ ! -e parts/ystar_table.csv ] || { echo "a table from an incomplete run"; exit 1; }
"$ccnbd" "${args[@]}" -o parts 2>/dev/null
same np1 parts && echo "stopped + resumed = uninterrupted"
"$ccnbd" "${args[@]}" -o killed 2>/dev/null & pid=$!
while [ "$(ls killed/members/*[0-9].json 2>/dev/null | wc -l)" -lt 3 ]; do sleep 0.05; done
kill -9 $pid; wait $pid 2>/dev/null || true
n=$(ls killed/members/*[0-9].json | wc -l)
"$ccnbd" "${args[@]}" -o killed 2>/dev/null
same np1 killed && echo "killed after $n members + resumed = uninterrupted"
before=$(stat -c %Y np1/members/*[0-9].json | md5sum)
out=$("$ccnbd" "${args[@]}" -o np1 2>&1 | tail -1)
[ "$(stat -c %Y np1/members/*[0-9].json | md5sum)" = "$before" ] || { echo "recomputed"; exit 1; }
echo "resume of a finished run: nothing recomputed ($out)"
