#!/bin/sh
# The critical front at the peak of DEM CCNBD runs (issues 4, 6, 9; docs/dem-model.md Sect. 10):
# one Markdown row per RUN_DIR from RUN_DIR/summary.json and RUN_DIR/gmethod/gmethod.json
# (`ccnbd gmethod RUN_DIR --E 3.66 --nu 0.28` or bench/gmethod_run RUN_DIR 3.66 0.28 first):
# specimen, particles, steps, AE events up to the peak / all, P_max, fracture area at the peak,
# alpha_eq (gmethod.json peak.alpha_equivalent), points of critical_front.csv, G, K_IC plane
# strain, warnings, CPU seconds of the time loop and wall seconds of the run.
#   scripts/dem-front-table.sh RUN_DIR...
set -e
echo "| run | specimen | particles | steps | AE to peak / all | P_max [N] | area at peak [mm^2] | alpha_eq | front points | G [J/m^2] | K_IC [MPa m^0.5] | warnings | loop CPU [s] | wall [s] |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for d in "$@"; do
  python3 - "$d" <<'PY'
import json, sys, os
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
g = json.load(open(os.path.join(d, "gmethod", "gmethod.json")))
pts = sum(1 for l in open(os.path.join(d, "gmethod", "critical_front.csv"))
          if l.strip() and not l.startswith("#") and not l.startswith("x_m"))
pk = g["peak"]
print("| %s | %s | %d | %d | %d / %d | %.0f | %.1f | %.3f | %d | %.1f | %.3f | %d | %.0f | %.0f |" % (
    os.path.basename(os.path.normpath(d)), s["specimen"], s["particles"], s["steps"],
    pk["events_up_to_peak"], g["n_events"], s["peak_force_N"], 1e6 * pk["area_m2"],
    pk["alpha_equivalent"], pts, g["G_J_per_m2"], g["kic_plane_strain_Pa_sqrt_m"] / 1e6,
    len(g["warnings"]), s.get("loop_cpu_seconds", 0), s["wall_seconds"]))
PY
done
