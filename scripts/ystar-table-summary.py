#!/usr/bin/env python3
"""Summary of a ccnbd ystar-table output folder, for docs/fem-ystar-table.md.

Prints: the grid's range and flags; how fast Y*_min changes along each grid direction (mean
|d ln Y*| between neighbouring nodes, per unit of the variable and per grid step); the closed
forms' errors; the held-out and reference checks; the cost.

Usage: scripts/ystar-table-summary.py OUT_DIR
"""
import collections
import csv
import json
import math
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def main(out):
    t = rows(f"{out}/ystar_table.csv")
    j = json.load(open(f"{out}/ystar_table.json"))
    y = [float(r["Ymin_energy"]) for r in t]
    print(f"geometries {len(t)}; Y*_min {min(y):.4f} .. {max(y):.4f}")
    flags = collections.Counter(f for r in t for f in r["flags"].split("|") if f != "none")
    print("flags (geometries carrying each):", dict(flags))
    print("unflagged geometries:", sum(1 for r in t if r["flags"] == "none"))
    lines = collections.defaultdict(list)
    for r in t:
        lines[(float(r["alpha0"]), float(r["alphaB"]))].append(r)
    a0s = sorted({k[0] for k in lines})
    aBs = sorted({k[1] for k in lines})
    # along alpha1 (within a line)
    d1 = []
    for rs in lines.values():
        for p, q in zip(rs, rs[1:]):
            da = float(q["alpha1"]) - float(p["alpha1"])
            d1.append((abs(math.log(float(q["Ymin_energy"]) / float(p["Ymin_energy"]))), da))
    print(f"along alpha1: mean |d ln Y| per node step {sum(a for a, _ in d1) / len(d1):.4f}, "
          f"per unit alpha1 {sum(a / b for a, b in d1) / len(d1):.3f}")

    # along alpha0 and alphaB at equal t (the same node of two lines with as many nodes)
    def across(pairs):
        d = []
        for (ka, kb), step in pairs:
            ra, rb = lines[ka], lines[kb]
            if len(ra) != len(rb):
                continue
            for p, q in zip(ra, rb):
                d.append((abs(math.log(float(q["Ymin_energy"]) / float(p["Ymin_energy"]))), step))
        return d
    d0 = across([(((a, b), (c, b)), c - a) for b in aBs for a, c in zip(a0s, a0s[1:])])
    dB = across([(((a, b), (a, c)), c - b) for a in a0s for b, c in zip(aBs, aBs[1:])])
    for name, d in (("alpha0", d0), ("alphaB", dB)):
        if d:
            print(f"along {name}: mean |d ln Y| per node step {sum(a for a, _ in d) / len(d):.4f}, "
                  f"per unit {name} {sum(a / b for a, b in d) / len(d):.3f} ({len(d)} pairs)")
    uv, sm = j["closed_form_isrm_uv"], j["closed_form_smooth"]
    print(f"u exp(v alpha1): max {100 * uv['max_relative_error']:.3f} %, "
          f"rms {100 * uv['rms_relative_error']:.3f} % on the nodes")
    print(f"smooth degree {sm['degree']}: max {100 * sm['max_relative_error']:.3f} %, "
          f"rms {100 * sm['rms_relative_error']:.3f} % on the nodes")
    for part in ("held_out", "references"):
        h = j[part]
        print(part, {k: (round(100 * v["max_abs_relative_error"], 3), round(100 * v["rms_relative_error"], 3))
                     for k, v in h.items() if isinstance(v, dict)}, "(max %, rms %)")
    for r in rows(f"{out}/references.csv"):
        print(f"  {r['name']}: direct {r['Ymin_direct']}, table {r['Ymin_table']} ({100 * float(r['error_table']):+.2f} %), "
              f"u-v {r['Ymin_uv']} ({100 * float(r['error_uv']):+.2f} %), Wang 2013 {r['Ymin_wang2013']}")
    print(f"cost: {j['cpu_s_total_grid']:.0f} CPU s for the grid, mean {j['cpu_s_per_geometry_mean']:.2f} s, "
          f"max {j['cpu_s_per_geometry_max']:.2f} s per geometry; {j['mpi_ranks']} ranks")


if __name__ == "__main__":
    main(sys.argv[1])
