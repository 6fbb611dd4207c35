#!/usr/bin/env python3
"""The two routes to Y*_energy of `ccnbd front ystar` on strongly curved and straight fronts
(issue 26, docs/fem-curved.md "Two routes"): the domain integral (with and without the q-domains
sliding along the saw-cut edge, rings.edge_slide) and the morph of the same mesh, at five front
element sizes, on C-8:

  parabola  x = 23 - 0.15 z^2 mm (radius of curvature 3.3 mm at z = 0, the centre 4.2 mm ahead
            of the ends: a front like the paper's Fig. 6 shapes, exaggerated)
  straight  x = a_eq, the straight front of the same cracked area (the STCA at equal area)

Usage: scripts/curved-front-routes.py [BUILD_DIR] [OUT_CSV]   (about 6 min on 2 cores)
       scripts/curved-front-routes.py --summary [CSV]           (the summary of a finished CSV)
"""
import csv, json, math, os, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
out_csv = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "docs", "fem-curved-routes.csv")
ccnbd = os.path.join(build, "cli", "ccnbd")
spec = os.path.join(root, "data", "dazhou-ccnbd.csv")
work = tempfile.mkdtemp(prefix="ccnbd-routes-")
sizes_mm = [0.5, 0.35, 0.25, 0.18, 0.125]


def write_front(path, pts):
    with open(path, "w") as f:
        f.write("x_mm,z_mm\n")
        for x, z in pts:
            f.write("%.6f,%.6f\n" % (x, z))


def run(front, name, h_mm, slide):
    out = os.path.join(work, "%s-h%g-s%d" % (name, h_mm, slide))
    subprocess.run([ccnbd, "--quiet", "front", "ystar", "-s", spec, "--specimen", "C-8", "-o", out,
                    "--front", front, "--set", "mesh.h_front=%g" % (h_mm * 1e-3),
                    "--set", "rings.edge_slide=%d" % slide],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "front_ystar.json")))


def summary(rows):
    """Per front element size: the curvature ratio Y*(parabola)/Y*(straight, same area) - 1 by
    each route (edge rule on), and the routes' difference on each front."""
    for h in sizes_mm:
        get = lambda front, key: [float(x[key]) for x in rows if x["front"] == front and
                                  abs(float(x["h_front_m"]) - h * 1e-3) < 1e-9 and
                                  int(x["edge_slide"]) == 1][0]
        p_d, p_m = get("parabola", "Y_energy_domain_integral"), get("parabola", "Y_energy_morph")
        s_d, s_m = (get("straight_equal_area", "Y_energy_domain_integral"),
                    get("straight_equal_area", "Y_energy_morph"))
        print("h %.3f mm: parabola / straight - 1: domain integral %+.2f %%, morph %+.2f %%; "
              "routes differ by %+.2f %% (parabola), %+.2f %% (straight)" % (
                  h, 100 * (p_d / s_d - 1), 100 * (p_m / s_m - 1), 100 * (p_m / p_d - 1),
                  100 * (s_m / s_d - 1)))


if len(sys.argv) > 1 and sys.argv[1] == "--summary":  # of an existing CSV
    with open(sys.argv[2] if len(sys.argv) > 2 else out_csv.replace("--summary", "")) as f:
        summary(list(csv.DictReader(l for l in f if not l.startswith("#"))))
    sys.exit(0)

parabola = os.path.join(work, "parabola.csv")
write_front(parabola, [(23 - 0.15 * (0.2 * i) ** 2, 0.2 * i) for i in range(81)])
# the straight front of the same area, from the parabola's own result at the default mesh
ref = run(parabola, "parabola", 0.5, 1)
a_eq_mm = ref["alpha_equivalent"] * 36.9
straight = os.path.join(work, "straight.csv")
write_front(straight, [(a_eq_mm, 0.0), (a_eq_mm, 20.0)])

rows = []
for name, front in (("parabola", parabola), ("straight_equal_area", straight)):
    for h in sizes_mm:
        for slide in (1, 0):
            j = run(front, name, h, slide)
            s = j["second_route"]
            rows.append({"front": name, "h_front_m": h * 1e-3, "edge_slide": slide,
                         "dofs": j["dofs"], "area_ligament_m2": j["area_ligament_m2"],
                         "alpha_equivalent": j["alpha_equivalent"],
                         "Y_energy_domain_integral": j["Y_energy"],
                         "Y_energy_morph": s["Y_energy_morph"],
                         "difference_morph_minus_domain": s["difference"],
                         "K_nonuniformity": j["K_nonuniformity"],
                         "flags": "; ".join(f.split(":")[0] for f in j["flags"]),
                         "wall_s": j["wall_s"]["total"]})
            print("%s h %.3f mm slide %d: domain %.4f morph %.4f (%+.2f %%) %d DoFs" % (
                name, h, slide, j["Y_energy"], s["Y_energy_morph"], 100 * s["difference"],
                j["dofs"]), file=sys.stderr)

tmp = out_csv + ".tmp"
with open(tmp, "w", newline="") as f:
    f.write("# scripts/curved-front-routes.py: C-8, P = 5448.4 N, E 3.66 GPa, nu 0.28 (defaults), "
            "two routes to Y*_energy at five front element sizes\n")
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
os.replace(tmp, out_csv)

summary(rows)
