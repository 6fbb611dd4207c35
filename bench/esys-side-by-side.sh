#!/bin/bash
# Our DEM engine and ESyS-Particle side by side on the same packing (issue 28, item 1), a
# benchmark: bench/dem_bench packs SCENE, writes its particles and bonds as an ESyS geometry file
# (--write-esys-geo) and times STEPS steps of our time loop at 1 and 2 threads; then
# bench/esys/esys_bench.py times STEPS steps of ESyS-Particle on that file at 1 and 2 workers
# (RotSphere particles, RotBond bonds for every bond of ours, RotFriction contacts for the
# unbonded touching pairs, bonds unbreakable: ESyS's bond is unstressed only at contact and our
# bonded pairs lie up to a few % of r_i + r_j apart). Prints both rates, best of each, and the
# ratio in bond updates per second (bonds x steps / wall s) and particle steps per second.
#
# ESyS-Particle is optional, needed by this script alone: `apt-get install esys-particle`
# (Debian 12: 2.3.5). Run it on a quiet machine: both codes are timed by wall clock.
# Usage: bench/esys-side-by-side.sh [SCENE] [STEPS]   (env: BUILD=build, OUT=out/esys-side-by-side)
set -euo pipefail
scene=${1:-data/scenes/ccnbd-c8-level1.toml}
steps=${2:-1000}
build=${BUILD:-build}
out=${OUT:-out/esys-side-by-side}
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v esysparticle > /dev/null; then
  echo "esys-side-by-side: ESyS-Particle is not installed (optional, for this benchmark only):" \
       "apt-get install esys-particle" >&2
  exit 2
fi
mkdir -p "$out"
"$build/bench/dem_bench" --scene "$scene" --steps "$steps" --threads-max 2 \
  --write-esys-geo "$out/packing.geo" --benchmark_format=json > "$out/ours.json" 2> "$out/ours.log"
grep "wrote" "$out/ours.log"
: > "$out/esys.txt"
for w in 1 2; do
  /usr/bin/python3 "$here/esys/esys_bench.py" --geo "$out/packing.geo" --workers "$w" \
    --steps "$steps" --unbreakable 2> "$out/esys-$w.log" | grep '^esys:' | tee -a "$out/esys.txt"
done
/usr/bin/python3 - "$out/ours.json" "$out/esys.txt" "$scene" "$steps" <<'PY' | tee "$out/summary.txt"
import json, sys
ours = json.load(open(sys.argv[1]))["benchmarks"]
esys = []
for line in open(sys.argv[2]):
    f = line.split()[1:]
    esys.append({f[k]: float(f[k + 1]) for k in range(0, len(f) - 1, 2)})
print(f"scene {sys.argv[3]}, {sys.argv[4]} steps, same packing for both")
for b in ours:
    print(f"ours {b['name'].split('/')[2]} thread(s): particle_steps/s {b['particle_steps/s']:.4g}, "
          f"bond_updates/s {b['bond_updates/s']:.4g}")
for e in esys:
    print(f"ESyS {int(e['workers'])} worker(s): particle_steps/s {e['particle_steps_per_s']:.4g}, "
          f"bond_updates/s {e['bond_updates_per_s']:.4g} ({int(e['bonds'])} bonds)")
bo = max(b["bond_updates/s"] for b in ours); be = max(e["bond_updates_per_s"] for e in esys)
po = max(b["particle_steps/s"] for b in ours); pe = max(e["particle_steps_per_s"] for e in esys)
print(f"ratio, best of each: bond updates/s {bo / be:.2f}x, particle steps/s {po / pe:.2f}x")
PY
