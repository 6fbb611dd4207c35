#!/usr/bin/env python3
"""Checks a `ccnbd report` folder (tests/cli/report.tests.cmake): report.html parses with every
element closed in order and unique ids, every table cell is filled, every method cell of the main
table shows the K_IC of results.json (3 decimals, MPa m^0.5) or 'not computed: <reason>', and
every figure of results.json has its SVG and CSV or a reason. Usage: check_report.py DIR
check_report.py --same DIR1 DIR2: the two reports' cells (computed, K_IC, Y*, reason, flags)
are identical (e.g. --jobs 1 against --jobs 2).
check_report.py --seeds N DIR: every computed G-method cell holds N seeds in results.json (each
with its measured parts; where fem_curved ran, the consistency check over the N seeds and the
second route on the DEM front), its
K_IC is their mean, its 95 % interval is there and positive (and in the table), and its Fig. 7
data file holds the G the method used (gmethod.json of the figures' seed)."""
import csv
import json
import math
import os
import sys
from html.parser import HTMLParser

VOID = {"meta", "img", "br", "hr", "link", "input", "source", "col", "wbr"}
# SVG elements written self-closed (<rect .../>) arrive as handle_startendtag.


class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.errors, self.ids = [], [], {}
        self.tables, self.cell = [], None

    def handle_starttag(self, tag, attrs):
        self._ids(attrs)
        if tag in VOID:
            return
        self.stack.append(tag)
        if tag == "table":
            self.tables.append([])
        elif tag == "tr" and self.tables:
            self.tables[-1].append([])
        elif tag in ("td", "th"):
            self.cell = ""

    def handle_startendtag(self, tag, attrs):
        self._ids(attrs)

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append("line %d: </%s> closes <%s>" % (self.getpos()[0], tag,
                                                               self.stack[-1] if self.stack else "nothing"))
            return
        self.stack.pop()
        if tag in ("td", "th") and self.tables and self.tables[-1]:
            self.tables[-1][-1].append(self.cell.strip())
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data

    def _ids(self, attrs):
        for k, v in attrs:
            if k == "id":
                self.ids[v] = self.ids.get(v, 0) + 1


def main(d):
    fail = []
    page = Page()
    with open(os.path.join(d, "report.html"), encoding="utf-8") as f:
        page.feed(f.read())
    page.close()
    fail += page.errors
    if page.stack:
        fail.append("unclosed elements at the end: %s" % page.stack)
    fail += ["duplicate id '%s' (%d times)" % (k, n) for k, n in page.ids.items() if n > 1]
    ncells = 0
    for t in page.tables:
        for row in t:
            for c in row:
                ncells += 1
                if not c:
                    fail.append("empty table cell in row %s" % row)
    with open(os.path.join(d, "results.json"), encoding="utf-8") as f:
        res = json.load(f)
    main_table = page.tables[0]
    header = main_table[0]
    for row in main_table[1:]:
        spec = next(s for s in res["specimens"] if s["specimen"] == row[0])
        for m in res["methods"]:
            col = next(i for i, h in enumerate(header) if h.startswith(m["label"] + ":"))
            cell, r = row[col], spec["methods"][m["key"]]
            if r["computed"]:
                want = "%.3f" % (r["kic_Pa_sqrt_m"] / 1e6)
                if want not in cell:
                    fail.append("%s/%s: table '%s', results.json %s" % (row[0], m["key"], cell, want))
            elif not cell.startswith("not computed: " + r["reason"]):
                fail.append("%s/%s: table '%s', results.json reason '%s'" % (row[0], m["key"], cell,
                                                                            r["reason"]))
    for fig in res["figures"]:
        if fig["computed"]:
            for key in ("svg", "csv"):
                if not os.path.isfile(os.path.join(d, fig[key])):
                    fail.append("figure %s: no %s" % (fig["id"], fig[key]))
        elif not fig.get("reason"):
            fail.append("figure %s: not computed without a reason" % fig["id"])
    # The stability table: one row per method and flag, counting results.json's rows.
    stab = [t for t in page.tables if t and t[0] == ["method", "flag", "specimens", "rows",
                                                     "first reason"]]
    causes = {(x["method"], x["flag"]) for x in res["stability"]}
    rows = len(stab[0]) - 1 if stab else 0
    if rows != len(causes):
        fail.append("stability table: %d rows, results.json: %d causes" % (rows, len(causes)))
    counted = sum(int(r[3]) for r in stab[0][1:]) if stab else 0
    if counted != len(res["stability"]):
        fail.append("stability table counts %d rows, results.json: %d" %
                    (counted, len(res["stability"])))
    for f in fail:
        print("check_report: " + f)
    if fail:
        return 1
    print("check_report: ok, %d table cells, %d figures (%d drawn), %d ids" %
          (ncells, len(res["figures"]), sum(f["computed"] for f in res["figures"]), len(page.ids)))
    return 0


def cells(d):
    with open(os.path.join(d, "results.json"), encoding="utf-8") as f:
        res = json.load(f)
    out = {}
    norm = lambda t: None if t is None else t.replace(os.path.abspath(d), "OUT").replace(d, "OUT")
    for s in res["specimens"]:
        for k, r in s["methods"].items():
            out[(s["specimen"], k)] = (r["computed"], r.get("kic_Pa_sqrt_m"), r.get("ystar"),
                                       norm(r.get("reason")),
                                       norm(json.dumps(r.get("flags"), sort_keys=True)))
    return out


def same(d1, d2):
    a, b = cells(d1), cells(d2)
    fail = ["%s/%s: %s against %s" % (k[0], k[1], a.get(k), b.get(k))
            for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
    for f in fail:
        print("check_report: " + f)
    if fail or not a:
        return 1
    print("check_report: same, %d cells" % len(a))
    return 0


def seeds(n, d):
    with open(os.path.join(d, "results.json"), encoding="utf-8") as f:
        res = json.load(f)
    fail, cells = [], 0
    for s in res["specimens"]:
        c = s["methods"].get("g_method")
        if not c or not c["computed"]:
            continue
        cells += 1
        det, name = c["details"], s["specimen"]
        ks = [x["kic_plane_strain_Pa_sqrt_m"] for x in det["seeds"]]
        if len(ks) != n:
            fail.append("%s: %d seeds, expected %d" % (name, len(ks), n))
        if len({x["seed"] for x in det["seeds"]}) != len(ks):
            fail.append("%s: repeated seeds %s" % (name, [x["seed"] for x in det["seeds"]]))
        mean = sum(ks) / len(ks)
        if abs(c["kic_Pa_sqrt_m"] - mean) > 1e-9 * abs(mean):
            fail.append("%s: K_IC %r is not the seeds' mean %r" % (name, c["kic_Pa_sqrt_m"], mean))
        iv = det.get("kic_interval", {})
        hw = c.get("kic_interval95_half_width_Pa_sqrt_m", 0)
        if not hw > 0 or abs(iv.get("half_width_Pa_sqrt_m", -1) - hw) > 1e-9 * hw:
            fail.append("%s: no positive 95 %% interval (%r, %r)" % (name, hw, iv))
        if iv.get("n_seeds") != n:
            fail.append("%s: interval over %r seeds" % (name, iv.get("n_seeds")))
        with open(c["files"]["gmethod_json"], encoding="utf-8") as f:
            g_used = json.load(f)["G_J_per_m2"]
        fig7 = os.path.join(d, "fig7_energy_area_%s.csv" % name)
        with open(fig7, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        g_fig = {float(r["G_used_J_per_m2"]) for r in rows}
        if len(g_fig) != 1 or abs(g_fig.pop() - g_used) > 1e-6 * abs(g_used):
            fail.append("%s: Fig. 7 data hold G %s, the method used %r" % (name, g_fig, g_used))
        # issue 26, item 5: every seed carries its measured parts
        for x in det["seeds"]:
            p = x.get("parts")
            if not isinstance(p, dict) or not 0 <= p.get("off_plane_energy_fraction", -1) <= 1 \
                    or p.get("events", 0) <= 0 or not x.get("peak_alpha_equivalent", 0) > 0:
                fail.append("%s seed %s: no measured parts %r" % (name, x.get("seed"), p))
        # and, where the curved-front stage ran, the consistency check over every seed
        cf = s["methods"].get("fem_curved")
        if cf and cf["computed"]:
            cs = cf["details"].get("consistency_over_seeds")
            if not isinstance(cs, dict) or cs.get("n_seeds") != n or \
                    len(cs.get("per_seed", [])) != n or not cs.get("half_width_95", 0) > 0:
                fail.append("%s: consistency over seeds %r" % (name, cs))
            sr = cf["details"].get("second_route")
            if not isinstance(sr, dict) or not sr.get("Y_energy_morph", 0) > 0:
                fail.append("%s: no second route on the DEM front %r" % (name, sr))
            flagged = any(f.startswith("energy_routes_disagree") for f in cf["details"]["flags"])
            if flagged != (abs(sr["difference"]) > sr["tolerance"]):
                fail.append("%s: routes differ by %r, flagged %r" % (name, sr["difference"], flagged))
    for x in fail:
        print("check_report: " + x)
    if fail or not cells:
        print("check_report: no computed G-method cell" if not cells else "")
        return 1
    print("check_report: seeds ok, %d G-method cells with %d seeds" % (cells, n))
    return 0


def sigma_t_from_dem(d):
    """The cohesive cells' sigma_t is the DEM Brazilian strength 2 P/(pi D B) of the run the
    method names, and no cell is flagged 'assumed sigma_t'."""
    with open(os.path.join(d, "results.json"), encoding="utf-8") as f:
        res = json.load(f)
    src = next(m["source"] for m in res["methods"] if m["key"] == "cohesive")
    fail = []
    if "Brazilian strength" not in src:
        fail.append("cohesive source names no Brazilian strength: " + src)
    run = res["specimens"][0]["methods"]["cohesive"]["details"]["sigma_t_from_dem"]["run_dir"]
    if run not in src:
        fail.append("cohesive source does not name the Brazilian run " + run)
    with open(os.path.join(run, "summary.json"), encoding="utf-8") as f:
        p = json.load(f)["peak_force_N"]
    for s in res["specimens"]:
        c = s["methods"]["cohesive"]
        # The Brazilian disc is the scene's specimen (C-8 here): D = 2 R, B of its row.
        want = 2 * p / (math.pi * 2 * s["R_m"] * s["B_m"])
        got = c.get("details", {}).get("sigma_t_Pa")
        if got is None or abs(got - want) > 1e-6 * want:
            fail.append("%s: sigma_t %r, Brazilian 2P/(pi D B) = %r" % (s["specimen"], got, want))
        if any(x["flag"] == "assumed sigma_t" for x in c["flags"]):
            fail.append("%s: flagged 'assumed sigma_t'" % s["specimen"])
    for x in fail:
        print("check_report: " + x)
    if fail:
        return 1
    print("check_report: sigma_t ok, %.4g MPa from %s" % (want / 1e6, run))
    return 0


if __name__ == "__main__":
    if sys.argv[1] == "--sigma-t-from-dem":
        sys.exit(sigma_t_from_dem(sys.argv[2]))
    if sys.argv[1] == "--seeds":
        sys.exit(seeds(int(sys.argv[2]), sys.argv[3]))
    if sys.argv[1] == "--same":
        sys.exit(same(sys.argv[2], sys.argv[3]))
    sys.exit(main(sys.argv[1]))
