#!/usr/bin/env python3
"""Acceleration study of a DEM scene (issue 28, docs/dem-model.md Sect. 10, "Accelerations").

Runs the scene unaccelerated and with each acceleration (variants below), at --seeds seeds
(the scene's seed + 0, 1, ...), each run to post-peak 95 % without snapshots, then the G-method
on it, and compares every variant with the unaccelerated run of the same seed: P_max, G-method
K_IC, AE events and steps. A variant is harmless when the mean of its paired changes lies within
2 % or within the seed scatter (sample sd over the seeds of the unaccelerated run), whichever is
larger, for P_max, K_IC and the AE count.

Every variant keeps the platen speed in m/s, the ramp and the sampling in seconds: a probe
(--max-steps 0) reads the variant's time step, and the step displacement, ramp steps, sample
interval and step limit are scaled by the ratio of the time steps (times the variant's speed
factor for the displacement).

    scripts/dem-acceleration-study.py [--build build] [--scene S] [--out DIR] [--seeds 5]
        [--jobs 2] [--threads 1] [--variants base,dt10,...] [--E 3.66 --nu 0.28]

Writes DIR/runs.csv (one row per run), DIR/variants.csv and DIR/study.md (the table). Finished
runs (DIR/<variant>/s<seed>/gmethod/gmethod.json) are reused. The study runs a copy of
BUILD/cli/ccnbd (DIR/ccnbd), so the tree can be rebuilt meanwhile.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name: (scene overrides, speed factor in m/s, what it is)
VARIANTS = {
    "base": ({}, 1.0, "unaccelerated (the scene)"),
    "dt10": ({"time.safety_factor": "1.0"}, 1.0, "time step: safety factor 1.0"),
    "dt13": ({"time.safety_factor": "1.3"}, 1.0, "time step: safety factor 1.3"),
    "dt16": ({"time.safety_factor": "1.6"}, 1.0, "time step: safety factor 1.6 (stability probe)"),
    "dt20": ({"time.safety_factor": "2.0"}, 1.0, "time step: safety factor 2.0 (stability probe)"),
    "elastic4": ({"platen.elastic_speed_factor": "4"}, 1.0, "4x set speed until the first break"),
    "elastic8": ({"platen.elastic_speed_factor": "8"}, 1.0, "8x set speed until the first break"),
    "speed2": ({}, 2.0, "2x set speed throughout (servo on)"),
    "ds10": ({"time.density_scaling_quantile": "0.1"}, 1.0, "density scaling, quantile 0.1"),
    "ds25": ({"time.density_scaling_quantile": "0.25"}, 1.0, "density scaling, quantile 0.25"),
    "all": ({"time.safety_factor": "1.0", "platen.elastic_speed_factor": "4",
             "time.density_scaling_quantile": "0.1"}, 2.0,
            "all four: f_s 1.0, elastic 4x, 2x speed, density quantile 0.1"),
    "fast": ({"time.safety_factor": "1.3", "platen.elastic_speed_factor": "4",
              "time.density_scaling_quantile": "0.1"}, 1.0,
             "f_s 1.3, elastic 4x, density quantile 0.1 (set speed unchanged)"),
    "fast2": ({"time.safety_factor": "1.3", "platen.elastic_speed_factor": "4",
               "time.density_scaling_quantile": "0.1"}, 2.0,
              "f_s 1.3, elastic 4x, density quantile 0.1, 2x set speed"),
    "fast2e8": ({"time.safety_factor": "1.3", "platen.elastic_speed_factor": "8",
                 "time.density_scaling_quantile": "0.1"}, 2.0,
                "f_s 1.3, elastic 8x, density quantile 0.1, 2x set speed"),
}


def read_scene(path):
    """Lines of a scene file and the value of every section.key (first occurrence)."""
    lines = open(path).read().splitlines()
    values, sec = {}, ""
    for ln in lines:
        m = re.match(r"^\[([A-Za-z_]+)\]", ln)
        if m:
            sec = m.group(1)
            continue
        m = re.match(r"^([A-Za-z_]+)\s*=\s*([^#\s]+)", ln)
        if m:
            values.setdefault(sec + "." + m.group(1), m.group(2).strip("\"'"))
    return lines, values


def write_variant(lines, scene_dir, overrides, path):
    """The scene with overrides (section.key: value) replaced or added; specimen path absolute."""
    todo = dict(overrides)
    out, sec = [], ""

    def flush(s):
        for q in [q for q in todo if q.startswith(s + ".")]:
            out.append(q.split(".", 1)[1] + " = " + todo.pop(q))

    for ln in lines:
        m = re.match(r"^\[([A-Za-z_]+)\]", ln)
        if m:
            if sec:
                flush(sec)
            sec = m.group(1)
            out.append(ln)
            continue
        m = re.match(r"^([A-Za-z_]+)\s*=\s*([^#\s]+)", ln)
        if m:
            key = sec + "." + m.group(1)
            if key in todo:
                out.append(m.group(1) + " = " + todo.pop(key))
                continue
            if key == "scene.specimens":
                out.append('specimens = "%s"' % os.path.normpath(os.path.join(scene_dir, m.group(2).strip("\"'"))))
                continue
        out.append(ln)
    if sec:
        flush(sec)
    for s in sorted({q.split(".")[0] for q in todo}):
        out.append("[" + s + "]")
        flush(s)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, path)


def run(cmd, log):
    with open(log, "w") as f:
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode


def one_run(a, lines, values, scene_dir, name, seed_k, dt_base):
    over, speed, _ = VARIANTS[name]
    d = os.path.join(a.out, name, "s%d" % seed_k)
    os.makedirs(d, exist_ok=True)
    gm = os.path.join(d, "gmethod", "gmethod.json")
    summ = os.path.join(d, "summary.json")
    if not (os.path.exists(gm) and os.path.exists(summ)):
        seed = int(values.get("scene.seed", "1")) + seed_k
        base = dict(over)
        base.update({"scene.seed": str(seed), "run.snapshots": "no",
                     "run.stop_force_fraction": "0.95", "run.checkpoint_interval": "1000000000"})
        probe = os.path.join(d, "probe.toml")
        write_variant(lines, scene_dir, base, probe)
        if run([a.ccnbd, "dem", "run", probe, "--out", os.path.join(d, "probe"), "--max-steps",
                "0", "--threads", str(a.threads), "--quiet"], os.path.join(d, "probe.log")):
            return {"variant": name, "seed": seed, "status": "probe failed"}
        dt = json.load(open(os.path.join(d, "probe", "summary.json")))["time_step_s"]
        r = dt / dt_base
        full = dict(base)
        full.update({
            "platen.step_displacement": "%.6g" % (float(values["platen.step_displacement"]) * r * speed),
            "platen.ramp_steps": str(max(1, round(int(values.get("platen.ramp_steps", "500")) / r / speed))),
            "run.sample_interval": str(max(1, round(int(values.get("run.sample_interval", "20")) / r))),
            "run.max_steps": str(round(int(values.get("run.max_steps", "200000")) / r))})
        scene = os.path.join(d, "scene.toml")
        write_variant(lines, scene_dir, full, scene)
        if run([a.ccnbd, "dem", "run", scene, "--out", d, "--threads", str(a.threads), "--quiet"],
               os.path.join(d, "run.log")):
            tail = open(os.path.join(d, "run.log")).read().strip().splitlines()[-1:]
            return {"variant": name, "seed": seed, "status": "failed: " + " ".join(tail)[:160]}
        if run([a.ccnbd, "gmethod", d, "--E", str(a.E), "--nu", str(a.nu), "--quiet"],
               os.path.join(d, "gmethod.log")):
            return {"variant": name, "seed": seed, "status": "gmethod failed"}
    s = json.load(open(summ))
    g = json.load(open(gm))
    # A peak at the first breaks (summary.json peak_at_first_break) is a dynamic overshoot, not a
    # fracture peak: the run counts as failed.
    status = "ok"
    if s.get("peak_at_first_break", s["platen"].get("force_at_first_break_N", 0) > 0.9 * s["peak_force_N"]):
        status = "false peak: at the first breaks (%.0f of %.0f N)" % (
            s["platen"].get("force_at_first_break_N", 0), s["peak_force_N"])
    return {"variant": name, "seed": s["seed"], "status": status,
            "time_step_s": s["time_step_s"], "steps": s["steps"],
            "step_at_first_break": s["platen"].get("step_at_first_break", -1),
            "step_at_peak": s["step_at_peak"], "P_max_N": s["peak_force_N"],
            "K_IC_MPa_m05": g["kic_plane_strain_Pa_sqrt_m"] / 1e6,
            "AE_events": s["ae"]["events"], "AE_up_to_peak": s["ae"]["events_up_to_peak"],
            "loop_s": s["loop_seconds"], "wall_s": s["wall_seconds"],
            "imbalance_worst": s["energy"]["imbalance_over_E_w_worst"],
            "scaled_particles": s.get("density_scaling", {}).get("scaled_particles", 0)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scene", default=os.path.join(ROOT, "data/scenes/ccnbd-c8-level1.toml"))
    ap.add_argument("--out", default="/tmp/dem-acceleration")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--E", type=float, default=3.66, help="GPa, for the G-method")
    ap.add_argument("--nu", type=float, default=0.28)
    a = ap.parse_args()
    # A copy of the program: rebuilding the tree during a long study must not swap it mid-run.
    os.makedirs(a.out, exist_ok=True)
    a.ccnbd = os.path.join(a.out, "ccnbd")
    shutil.copy2(os.path.join(a.build, "cli", "ccnbd"), a.ccnbd + ".tmp")
    os.replace(a.ccnbd + ".tmp", a.ccnbd)
    names = a.variants.split(",")
    for n in names:
        if n not in VARIANTS:
            sys.exit("dem-acceleration-study: unknown variant '%s' (valid: %s)" % (n, ", ".join(VARIANTS)))
    if "base" not in names:
        names.insert(0, "base")
    os.makedirs(a.out, exist_ok=True)
    lines, values = read_scene(a.scene)
    scene_dir = os.path.dirname(os.path.abspath(a.scene))
    # The unaccelerated time step (a probe of the scene itself).
    probe = os.path.join(a.out, "probe.toml")
    write_variant(lines, scene_dir, {"run.snapshots": "no"}, probe)
    if run([a.ccnbd, "dem", "run", probe, "--out", os.path.join(a.out, "probe"), "--max-steps", "0",
            "--quiet"], os.path.join(a.out, "probe.log")):
        sys.exit("dem-acceleration-study: the scene does not build (see %s/probe.log)" % a.out)
    dt_base = json.load(open(os.path.join(a.out, "probe", "summary.json")))["time_step_s"]
    jobs = [(n, k) for k in range(a.seeds) for n in names]
    rows = []
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        futs = {ex.submit(one_run, a, lines, values, scene_dir, n, k, dt_base): (n, k) for n, k in jobs}
        for f in cf.as_completed(futs):
            r = f.result()
            rows.append(r)
            print("%-9s seed %s: %s" % (r["variant"], r["seed"], r["status"]), file=sys.stderr)
    rows.sort(key=lambda r: (names.index(r["variant"]), r["seed"]))
    keys = ["variant", "seed", "status", "time_step_s", "steps", "step_at_first_break", "step_at_peak",
            "P_max_N", "K_IC_MPa_m05", "AE_events", "AE_up_to_peak", "loop_s", "wall_s",
            "imbalance_worst", "scaled_particles"]
    with open(os.path.join(a.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    base = {r["seed"]: r for r in rows if r["variant"] == "base" and r["status"] == "ok"}
    metrics = [("P_max_N", "P_max"), ("K_IC_MPa_m05", "K_IC"), ("AE_events", "AE")]
    scatter = {}
    for m, _ in metrics:
        v = [base[s][m] for s in base]
        scatter[m] = statistics.stdev(v) / statistics.mean(v) if len(v) > 1 else float("nan")
    table, vrows = [], []
    for n in names:
        ok = [r for r in rows if r["variant"] == n and r["status"] == "ok" and r["seed"] in base]
        bad = [r for r in rows if r["variant"] == n and r["status"] != "ok"]
        row = {"variant": n, "what": VARIANTS[n][2], "runs_ok": len(ok), "runs_failed": len(bad)}
        harmless = bool(ok) and not bad
        for m, short in metrics:
            if not ok:
                continue
            d = [r[m] / base[r["seed"]][m] - 1 for r in ok]
            mean_d = statistics.mean(d)
            bound = max(0.02, scatter[m])
            row[short + "_mean"] = statistics.mean(r[m] for r in ok)
            row[short + "_change"] = mean_d
            row[short + "_change_sd"] = statistics.stdev(d) if len(d) > 1 else 0.0
            row[short + "_bound"] = bound
            harmless = harmless and abs(mean_d) <= bound
        if ok:
            row["steps_mean"] = statistics.mean(r["steps"] for r in ok)
            row["step_ratio"] = statistics.mean(base[r["seed"]]["steps"] / r["steps"] for r in ok)
            row["loop_ratio"] = statistics.mean(base[r["seed"]]["loop_s"] / r["loop_s"] for r in ok)
        row["harmless"] = "yes" if harmless else ("-" if n == "base" else "no")
        if n == "base":
            row["harmless"] = "-"
        vrows.append(row)
        if bad:
            row["failure"] = bad[0]["status"]
    vkeys = ["variant", "what", "runs_ok", "runs_failed", "steps_mean", "step_ratio", "loop_ratio"]
    for _, s in metrics:
        vkeys += [s + "_mean", s + "_change", s + "_change_sd", s + "_bound"]
    vkeys += ["harmless", "failure"]
    with open(os.path.join(a.out, "variants.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, vkeys, extrasaction="ignore")
        w.writeheader()
        w.writerows(vrows)
    pct = lambda x: "%+.2f %%" % (100 * x)
    md = ["Scene `%s`, seeds %s, %d run(s) at a time, %d thread(s) each." % (
        os.path.relpath(a.scene, ROOT), ", ".join(str(s) for s in sorted(base)), a.jobs, a.threads),
        "Seed scatter of the unaccelerated runs (sd/mean): P_max %.2f %%, K_IC %.2f %%, AE %.2f %%." % tuple(
            100 * scatter[m] for m, _ in metrics), "",
        "| variant | what | runs | steps | fewer steps | P_max [N] | change | K_IC [MPa m^0.5] | change | AE | change | harmless |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in vrows:
        if not r["runs_ok"]:
            md.append("| %s | %s | 0 of %d | | | | | | | | | no: %s |" % (r["variant"], r["what"], r["runs_failed"], r.get("failure", "")))
            continue
        ch = lambda s: "-" if r["variant"] == "base" else pct(r[s + "_change"]) + " ± " + "%.2f" % (100 * r[s + "_change_sd"])
        md.append("| %s | %s | %d | %.0f | %.2fx | %.0f | %s | %.3f | %s | %.0f | %s | %s |" % (
            r["variant"], r["what"], r["runs_ok"], r["steps_mean"], r["step_ratio"], r["P_max_mean"], ch("P_max"),
            r["K_IC_mean"], ch("K_IC"), r["AE_mean"], ch("AE"), r["harmless"]))
    md.append("")
    md.append("change: mean ± sd over the seeds of the paired change against the unaccelerated run of the same seed; "
              "harmless: |mean change| <= max(2 %, seed scatter) for P_max, K_IC and AE, and no run failed.")
    with open(os.path.join(a.out, "study.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
