#!/bin/bash
# Bit identity of two builds (issue 30): the same level-1 DEM run, C-8 Y* curve, C-8 mesh and
# main report with each binary, then every file compared.
#   scripts/bit-identity.sh BIN_BEFORE BIN_AFTER OUT   (about 2 x 17 min on 2 cores)
# Copy the binaries first (a rebuild must not swap them mid-run).
set -euo pipefail
before=${1:?binary before}; after=${2:?binary after}; out=${3:?output folder}
mkdir -p "$out"
for tag in before after; do
  bin=$before; [ $tag = after ] && bin=$after
  rm -rf "$out/$tag"; mkdir -p "$out/$tag"
  "$bin" -q dem run data/scenes/ccnbd-c8-level1.toml --out "$out/$tag/dem" --threads 2
  "$bin" -q ystar -s data/dazhou-ccnbd.csv --specimen C-8 -o "$out/$tag/ystar"
  "$bin" -q mesh -s data/dazhou-ccnbd.csv --specimen C-8 --crack-length-alpha 0.55 -o "$out/$tag/mesh"
  "$bin" -q report --specimens data/dazhou-ccnbd.csv --out "$out/$tag/report" \
    --fem-convergence docs/fem-ystar-convergence-C-8.csv --dem-resolution docs/gmethod-study-calibrated-runs.csv
done
status=0
for f in force_displacement.csv energy.csv ae_events.csv used_parameters.toml checkpoints/*.bin; do
  for g in "$out"/before/dem/$f; do
    rel=${g#"$out"/before/}
    cmp "$g" "$out/after/$rel" && echo "identical: $rel" || status=1
  done
done
cmp "$out/before/ystar/front_K.csv" "$out/after/ystar/front_K.csv" && echo "identical: ystar/front_K.csv" || status=1
cmp "$out/before/mesh/ccnbd.msh" "$out/after/mesh/ccnbd.msh" && echo "identical: mesh/ccnbd.msh" || status=1
python3 - "$out" <<'PY' || status=1
import json, sys
out = sys.argv[1]
def strip(j):
    if isinstance(j, dict):
        return {k: strip(v) for k, v in j.items()
                if k not in ("timing", "provenance", "vtu") and not k.endswith(("_s", "seconds", "second"))}
    if isinstance(j, list):
        return [strip(x) for x in j]
    return j
for f in ("dem/summary.json", "ystar/ystar.json"):
    a = strip(json.load(open(f"{out}/before/{f}"))); b = strip(json.load(open(f"{out}/after/{f}")))
    print(("identical (less timings and provenance): " if a == b else "DIFFERENT: ") + f)
    if a != b: sys.exit(1)
PY
for f in "$out"/before/report/*.csv; do
  cmp "$f" "$out/after/report/${f##*/}" || status=1
done
echo "report CSVs compared"
python3 scripts/compare-report-results.py "$out/before/report" "$out/after/report" || status=1
exit $status
