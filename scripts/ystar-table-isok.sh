#!/bin/bash
# Curved (iso-K) fronts across the validity range (issue 27, item 6): ccnbd front isok on the
# first N held-out geometries of a ccnbd ystar-table run (random, off the grid), 3 crack areas
# 0.06 apart in alpha centred on each geometry's STCA alpha_m (the report's iso-K level), two at
# a time. Writes docs/ystar-table/isok.csv: Y*_min,iso against the STCA Y*_min on the same meshes.
# Usage: scripts/ystar-table-isok.sh [TABLE_OUT=out/ystar-table] [N=20] [CCNBD=build/cli/ccnbd]
set -uo pipefail
table=${1:-out/ystar-table} n=${2:-20} ccnbd=${3:-build/cli/ccnbd}
work=out/ystar-table-isok
mkdir -p "$work" docs/ystar-table
python3 - "$table" "$n" "$work" <<'PY'
import csv, json, sys
table, n, work = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = [r for r in csv.DictReader(l for l in open(f"{table}/held_out.csv") if not l.startswith("#"))][:n]
with open(f"{work}/specimens.csv", "w") as f, open(f"{work}/jobs.txt", "w") as jobs:
    f.write("# the held-out geometries of ccnbd ystar-table (R 37.5 mm, P = 1.8e5 N/m * B)\n")
    f.write("specimen,R_mm,B_mm,alpha0,alpha1,alphaB,Pmax_N\n")
    for r in rows:
        a0, a1, aB = float(r["alpha0"]), float(r["alpha1"]), float(r["alphaB"])
        m = json.load(open(f"{table}/checks/{r['name']}.json"))["result"]["alpha_m_energy"]
        lo, hi = max(a0 + 0.02, m - 0.06), min(a1 - 0.02, m + 0.06)
        f.write(f"{r['name']},37.5,{37.5 * aB:.6f},{a0:.8f},{a1:.8f},{aB:.8f},{1.8e5 * 37.5e-3 * aB:.3f}\n")
        jobs.write(f"{r['name']} {lo:.5f} {hi:.5f}\n")
PY
run_one() {
  name=$1 lo=$2 hi=$3
  [ -f "$work/$name/isok.json" ] && return 0
  "$ccnbd" -q front isok -s "$work/specimens.csv" --specimen "$name" -o "$work/$name" \
    --set isok.n_areas=3 --set isok.alpha_min="$lo" --set isok.alpha_max="$hi" \
    > "$work/$name.log" 2>&1 || echo "$name failed: $(tail -1 "$work/$name.log")"
}
export -f run_one; export work ccnbd
t0=$(date +%s)
xargs -P 2 -L 1 bash -c 'run_one "$0" "$1" "$2"' < "$work/jobs.txt"
echo "wall $(( $(date +%s) - t0 )) s" >&2
python3 - "$work" <<'PY'
import csv, json, os, sys
work = sys.argv[1]
out = ["# ccnbd front isok on the held-out geometries of ccnbd ystar-table (scripts/ystar-table-isok.sh):",
       "# Y*_min,iso (iso-K fronts, fitted over 3 areas) against the STCA Y*_min on the same meshes",
       "name,alpha0,alpha1,alphaB,ymin_iso,ymin_stca_same_mesh,iso_over_stca_minus_1,skipped_areas,status"]
spec = {r["specimen"]: r for r in csv.DictReader(l for l in open(f"{work}/specimens.csv") if not l.startswith("#"))}
for name, s in spec.items():
    p = f"{work}/{name}/isok.json"
    if not os.path.exists(p):
        msg = open(f"{work}/{name}.log").read().strip().splitlines()[-1:] if os.path.exists(f"{work}/{name}.log") else ["not run"]
        out.append(f"{name},{s['alpha0']},{s['alpha1']},{s['alphaB']},nan,nan,nan,nan,\"failed: {msg[0][:160]}\"")
        continue
    j = json.load(open(p))
    iso, st = j["iso_min"]["ymin"], j.get("stca_min_same_mesh", {}).get("ymin", float("nan"))
    out.append(f"{name},{s['alpha0']},{s['alpha1']},{s['alphaB']},{iso:.5f},{st:.5f},{iso / st - 1:.4f},{len(j.get('skipped_areas', []))},computed")
open("docs/ystar-table/isok.csv", "w").write("\n".join(out) + "\n")
print("\n".join(out))
PY
