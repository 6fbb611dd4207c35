#!/bin/bash
# ccnbd gmethod-study as an ensemble: np 1 and np 2 give identical run records (members/), and a
# second call recomputes nothing. Usage: gmethod_study_ensemble.sh CCNBD MPIRUN WORKDIR SCENE
set -euo pipefail
ccnbd=$1 mpirun=$2 work=$3 scene=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
args=(-q gmethod-study "$scene" --E 3.66 --nu 0.28 --seeds 2 --seeded-levels 1 --threads 1)
"$ccnbd" "${args[@]}" -o np1
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$ccnbd" "${args[@]}" -o np2 >/dev/null
grep -q '"mpi_rank": 1' np2/members/*.cost.json
for f in np1/members/*[0-9].json; do cmp "$f" "np2/${f#np1/}"; done
echo "np 1 = np 2: $(ls np1/members/*[0-9].json | wc -l) run records identical"
before=$(stat -c %Y np1/members/*[0-9].json | md5sum)
"$ccnbd" "${args[@]}" -o np1 >/dev/null
[ "$(stat -c %Y np1/members/*[0-9].json | md5sum)" = "$before" ] || { echo "recomputed"; exit 1; }
echo "a second call recomputes nothing"
