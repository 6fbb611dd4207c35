#!/bin/bash
# Speed of `ccnbd ystar` (issue #10): the whole Y*(alpha) curve (14 crack lengths) + Y*_min of one
# specimen at the default level, 1 rank and 2 ranks (alpha-parallel), and one-alpha runs of the ML
# settings compared in docs/fem-ystar.md ("Speed"). Usage: scripts/fem-speed.sh BUILD_DIR OUT_DIR
# Reads data/dazhou-ccnbd.csv; prints the time split that ystar.json records ("timing").
set -euo pipefail
build=${1:?build dir}; out=${2:?output dir}; spec=${SPECIMEN:-C-8}
ccnbd="$build/cli/ccnbd"; mkdir -p "$out"
split() { python3 - "$1" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); t = j["timing"]
print(f'{sys.argv[1]}: Y*_min {j["ymin"]:.5f} alpha_m {j["alpha_m"]:.4f}, wall {t["wall_s"]:.1f} s; ' +
      ', '.join(f'{k} {v:.1f}' for k, v in t.items() if k.endswith("_s") and k != "wall_s") +
      f'; iterations {sum(c["iterations"] for c in j["curve"])}')
PY
}
# ML settings at one crack length (alpha = 0.53, default mesh)
one() { local name=$1; shift
  "$ccnbd" -q ystar -s data/dazhou-ccnbd.csv --specimen "$spec" -o "$out/one-$name" --no-vtu \
    --set ystar.n_alpha=1 --set ystar.alpha_min=0.53 "$@" > /dev/null
  python3 -c "import json,sys; j=json.load(open('$out/one-$name/ystar.json')); c=j['curve'][0]; t=c['timing']; print(f'$name: Y*_G {c[\"Y_energy\"]:.7f} Y*_mid {c[\"Y_mid\"]:.7f} it {c[\"iterations\"]} amg {t[\"amg_setup_s\"]:.2f} s cg {t[\"cg_solve_s\"]:.2f} s assembly {t[\"assembly_s\"]:.2f} s dofs {c[\"dofs\"]}')"
}
if [ "${ONE:-1}" = 1 ]; then
  one ref-dof-1e-10 --set fem.amg_nodal=0 --set fem.rel_tol=1e-10
  one nodal-1e-10   --set fem.rel_tol=1e-10
  one nodal-1e-8    --set fem.rel_tol=1e-8
  one nodal-1e-6    --set fem.rel_tol=1e-6
  one nodal-sweeps1 --set fem.amg_sweeps=1
  one nodal-thr0    --set fem.amg_threshold=0
  one nodal-plain   --set fem.amg_damping=0
fi
if [ "${CURVE:-1}" = 1 ]; then
  /usr/bin/time -f "1 rank: %e s wall, %U s user, %M kB peak" "$ccnbd" -q ystar -s data/dazhou-ccnbd.csv --specimen "$spec" -o "$out/curve-np1"
  split "$out/curve-np1/ystar.json"
  /usr/bin/time -f "2 ranks: %e s wall, %U s user, %M kB peak" mpirun --allow-run-as-root --oversubscribe -np 2 "$ccnbd" -q ystar -s data/dazhou-ccnbd.csv --specimen "$spec" -o "$out/curve-np2"
  split "$out/curve-np2/ystar.json"
fi
