#!/usr/bin/env python3
"""Merges the study_runs.csv of several `ccnbd gmethod-study` runs into one runs CSV and its
levels CSV, with the levels' summary as `ccnbd gmethod-study` computes it
(compare/src/gmethod_study.cpp summarize_study: mean and sample SD per level, K_IC relative to
the finest level, its standard error sqrt(sd_L^2/n_L + sd_F^2/n_F)/K_F (NaN when either level
has one run), within the tolerance when |rel| + 2 se <= tolerance). Rows of a later file replace
those of the same level and seed. Used for the paper-resolution level of the calibrated study
(issue 26), run on its own because it takes 40 min:
  scripts/gmethod-study-merge.py OUT_RUNS.csv OUT_LEVELS.csv RUNS1.csv [RUNS2.csv ...]
"""
import csv, math, os, sys

tol = 0.03
out_runs, out_levels, inputs = sys.argv[1], sys.argv[2], sys.argv[3:]
rows, fields = {}, None
for path in inputs:
    with open(path) as f:
        r = csv.DictReader(l for l in f if not l.startswith("#"))
        fields = fields or r.fieldnames
        for x in r:
            rows[(x["level"], x["seed"])] = x
runs = list(rows.values())


def write(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


with open(out_runs + ".tmp", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=fields)
    w.writeheader()
    w.writerows(runs)
os.replace(out_runs + ".tmp", out_runs)

levels = {}
for x in runs:
    levels.setdefault(x["level"], []).append(x)


def mean_sd(v):
    m = sum(v) / len(v)
    return m, (math.sqrt(sum((a - m) ** 2 for a in v) / (len(v) - 1)) if len(v) > 1 else 0.0)


L = []
for name, v in levels.items():
    k = [float(x["kic_plane_strain_Pa_sqrt_m"]) for x in v]
    p = [float(x["peak_force_N"]) for x in v]
    L.append({"level": name, "radius_mean_m": float(v[0]["radius_mean_m"]), "runs": len(v),
              "particles": sum(float(x["particles"]) for x in v) / len(v),
              "ae_events": sum(float(x["ae_events"]) for x in v) / len(v),
              "peak_force": mean_sd(p), "kic": mean_sd(k),
              "r2_min": min(float(x["r2_min"]) for x in v),
              "wall": sum(float(x["wall_s"]) for x in v) / len(v)})
L.sort(key=lambda a: -a["radius_mean_m"])
F = L[-1]
out = ["level,radius_mean_m,runs,particles,ae_events,peak_force_mean_N,peak_force_sd_N,"
       "kic_mean_Pa_sqrt_m,kic_sd_Pa_sqrt_m,kic_rel_to_finest,kic_rel_se,within_tolerance,r2_min,"
       "wall_mean_s"]
for a in L:
    fin = a is F
    rel = a["kic"][0] / F["kic"][0] - 1
    se = 0.0 if fin else (float("nan") if a["runs"] < 2 or F["runs"] < 2 else
                          math.sqrt(a["kic"][1] ** 2 / a["runs"] + F["kic"][1] ** 2 / F["runs"]) /
                          abs(F["kic"][0]))
    within = fin or (math.isfinite(se) and abs(rel) + 2 * se <= tol)
    out.append("%s,%g,%d,%g,%g,%g,%g,%g,%g,%g,%s,%d,%g,%g" % (
        a["level"], a["radius_mean_m"], a["runs"], a["particles"], a["ae_events"],
        a["peak_force"][0], a["peak_force"][1], a["kic"][0], a["kic"][1], rel,
        "nan" if not math.isfinite(se) else "%g" % se, within, a["r2_min"], a["wall"]))
write(out_levels, "\n".join(out) + "\n")
print("\n".join(out))
