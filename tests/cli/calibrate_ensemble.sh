#!/bin/bash
# ccnbd dem calibrate under mpirun (issue 27): the runs of each iteration (two strength seeds and
# the modulus scene) shared out over 2 ranks give the same calibration as one process: the same
# iterations (calibration.csv without its wall_s column) and the same material file up to the
# command line it names; a second call reuses the finished runs. Usage: calibrate_ensemble.sh CCNBD MPIRUN WORKDIR DATA [PYTHON3]
set -euo pipefail
ccnbd=$1 mpirun=$2 work=$3 data=$4 python=${5:-python3}
rm -rf "$work" && mkdir -p "$work" && cd "$work"
args=(dem calibrate --strength-scene "$data/scenes/ccnbd-c8-level0.toml" --target-pmax 5100
      --modulus-scene "$data/scenes/ucs-synthetic.toml" --target-E 1.40 --target-nu 0.166
      --tolerance 0.05 --max-iterations 2 --seeds 2 --threads 1)
"$ccnbd" -q "${args[@]}" --out np1 --material-out np1/material.toml
"$mpirun" --allow-run-as-root --oversubscribe -np 2 "$ccnbd" "${args[@]}" --out np2 \
  --material-out np2/material.toml 2> np2.log
grep -q "calibration runs: member 1 of 3 on rank 1 of 2" np2.log ||
  { echo "rank 1 ran no member"; cat np2.log; exit 1; }
[ "$(grep -c 'calibration 1: factors' np2.log)" = 1 ] ||
  { echo "the iteration was logged by more than one rank"; exit 1; }
diff <(cut -d, -f1-10 np1/calibration.csv) <(cut -d, -f1-10 np2/calibration.csv)
diff <(grep -v 'command' np1/material.toml | sed 's/np1/OUT/g') \
     <(grep -v 'command' np2/material.toml | sed 's/np2/OUT/g')
# the runs themselves: every summary.json entry but times, rates, machine and paths
"$python" - np1 np2 <<'PY'
import json, pathlib, re, sys
skip = re.compile(r"time|second|wall|rate|host|command|thread|machine|version")
def clean(x):
    if isinstance(x, dict):
        return {k: clean(v) for k, v in x.items() if not skip.search(k)}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x.replace("np1", "OUT").replace("np2", "OUT") if isinstance(x, str) else x
a, b = map(pathlib.Path, sys.argv[1:3])
files = sorted(a.glob("iter_*/*/summary.json"))
for f in files:
    if clean(json.load(open(f))) != clean(json.load(open(b / f.relative_to(a)))):
        sys.exit(f"{f}: np 1 and np 2 differ")
print(f"{len(files)} run summaries equal")
PY
# a repeated (or killed) calibration reuses its finished runs
before=$(stat -c %Y np1/iter_1/*/summary.json | md5sum)
"$ccnbd" "${args[@]}" --out np1 --material-out np1/material.toml 2> again.log
[ "$(stat -c %Y np1/iter_1/*/summary.json | md5sum)" = "$before" ] || { echo "recomputed"; exit 1; }
[ "$(grep -c 'reused (same scene' again.log)" = 3 ] || { echo "not reused"; cat again.log; exit 1; }
echo "np 1 = np 2: $(($(wc -l < np1/calibration.csv) - 1)) iterations, the same material"
