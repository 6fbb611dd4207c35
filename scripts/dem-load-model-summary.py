#!/usr/bin/env python3
"""Summary of scripts/dem-load-model.sh (issue 26): per load model, the mean over the seeds of
the DEM peak force, the G-method's G and plane-strain K_IC, the AE events up to the peak and the
share of them within 4 r_max of a platen (crushing), each with its SD and two-sided 95 % t
interval (t of check-multires.py), and the paired differences of every model from the first. Writes OUT/load-model-runs.csv (one row per run) and
OUT/load-model.csv (one row per model), and prints the table in Markdown.
Usage: scripts/dem-load-model-summary.py OUT MODEL...
"""
import csv, importlib.util, json, math, os, sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("multires", os.path.join(here, "check-multires.py"))
multires = importlib.util.module_from_spec(spec)
spec.loader.exec_module(multires)

QUANTITIES = [("peak_force_N", "P_max [N]", 1.0), ("G_J_per_m2", "G [J/m^2]", 1.0),
              ("kic_MPa_sqrt_m", "K_IC [MPa m^0.5]", 1.0), ("events_to_peak", "AE to peak", 1.0),
              ("near_platens", "near platens", 1.0), ("gmethod_warnings", "G-method warnings", 1.0)]


def run_row(out, model, name):
    d = os.path.join(out, name)
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(d, "gmethod", "gmethod.json")) as f:
        g = json.load(f)
    ae = s.get("ae", {})
    return {"model": model, "seed": s["seed"], "peak_force_N": s["peak_force_N"],
            "G_J_per_m2": g["G_J_per_m2"],
            "G_u_J_per_m2": g.get("G_standard_uncertainty_J_per_m2", float("nan")),
            "kic_MPa_sqrt_m": g["kic_plane_strain_Pa_sqrt_m"] / 1e6,
            "events_to_peak": ae.get("events_up_to_peak", -1),
            "near_platens": ae.get("fraction_near_platens_at_peak", float("nan")),
            "in_band": ae.get("fraction_in_band_at_peak", float("nan")),
            "gmethod_warnings": len(g.get("warnings", [])), "wall_s": s.get("wall_seconds", 0.0)}


def mean_sd_half(v):
    n = len(v)
    m = sum(v) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (n - 1)) if n > 1 else 0.0
    half = multires.t975(n - 1) * sd / math.sqrt(n) if n > 1 else float("nan")
    return m, sd, half


def main(argv):
    out, models = argv[1], argv[2:]
    rows = []
    for model in models:
        names = sorted(n for n in os.listdir(out)
                       if n.startswith(model + "-s") and os.path.isdir(os.path.join(out, n)))
        rows += [run_row(out, model, n) for n in names]
    keys = list(rows[0].keys())
    with open(os.path.join(out, "load-model-runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    header = ["model", "seeds"] + [lab for _, lab, _ in QUANTITIES]
    table, summary = [], []
    for model in models:
        rs = [r for r in rows if r["model"] == model]
        line, srow = [model, str(len(rs))], {"model": model, "seeds": len(rs)}
        for key, _, _ in QUANTITIES:
            m, sd, half = mean_sd_half([r[key] for r in rs])
            digits = 3 if key in ("kic_MPa_sqrt_m", "near_platens") else 1
            line.append("%.*f +- %.*f (SD %.*f)" % (digits, m, digits, half, digits, sd))
            srow.update({key + "_mean": m, key + "_sd": sd, key + "_half95": half})
        table.append(line)
        summary.append(srow)
    with open(os.path.join(out, "load-model.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(summary[0].keys()))
        w.writeheader()
        w.writerows(summary)
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for line in table:
        print("| " + " | ".join(line) + " |")
    print("\n(mean +- half-width of the 95 % t interval over the seeds, SD in brackets)")
    # Paired against the first model: the same seeds are the same packings, so the differences
    # seed by seed carry none of the packing scatter.
    base = {r["seed"]: r for r in rows if r["model"] == models[0]}
    print("\n| model - %s | pairs | P_max [N] | K_IC [MPa m^0.5] | near platens |" % models[0])
    print("|---|---|---|---|---|")
    for model in models[1:]:
        rs = [r for r in rows if r["model"] == model and r["seed"] in base]
        cells = []
        for key, digits in (("peak_force_N", 1), ("kic_MPa_sqrt_m", 3), ("near_platens", 3)):
            m, sd, half = mean_sd_half([r[key] - base[r["seed"]][key] for r in rs])
            cells.append("%+.*f +- %.*f" % (digits, m, digits, half))
        print("| %s | %d | %s |" % (model, len(rs), " | ".join(cells)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
