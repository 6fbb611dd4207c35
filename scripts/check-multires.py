#!/usr/bin/env python3
"""Multi-resolution packing against the uniform one (issue 5, docs/dem-calibration.md Sect. 3).

    scripts/check-multires.py STUDY_LEVELS_CSV UNIFORM_LEVEL BAND_LEVEL
                              [--tolerance 0.02] [--decide equivalence|not-outside]
    scripts/check-multires.py STUDY_RUNS_CSV UNIFORM_LEVEL BAND_LEVEL [--trim 0.2]
                              [--seeds LO-HI] [--critical C] [--paired] [...]

Reads the `study_levels.csv` of a `ccnbd gmethod-study` that ran both scenes (seeds drawn
independently on each side) and compares the band packing's mean P_max and mean K_IC (plane
strain) with the uniform packing's: the relative difference of the means d, its standard error
from the two seed spreads (Welch), and the 95 % confidence interval d +- t se (Student t with
the Welch-Satterthwaite degrees of freedom). Each quantity gets one verdict:

    within   the whole interval lies inside +-tolerance: equivalence shown (two one-sided tests
             at 2.5 % each);
    outside  the whole interval lies beyond +-tolerance: a difference larger than the tolerance
             shown;
    unresolved  neither: the seeds cannot decide at this scatter.

Given the `study_runs.csv` instead (one row per run), the same test runs on trimmed means
(Yuen 1974: the --trim fraction of the runs cut from each tail, winsorized variances, Welch's
degrees of freedom from the runs kept): robust against the rare run whose G-method fit fails
(a K_IC two or three times off). --trim 0 (default) gives the test on plain means, the same as
the levels table. --seeds LO-HI keeps the runs with LO <= seed <= HI (a runs table that holds
more seeds of one scene than of the other).

--paired (runs table, plain means) pairs the runs by seed, for a band whose packing shares the
uniform one's random numbers (`packing.band_source = uniform`: the same fine particles in the
band): the relative difference of the means over the seeds run on both sides, d = mean(b) /
mean(u) - 1, with the standard error of the ratio estimator, sd(b_s - (1 + d) u_s) /
(sqrt(n) mean(u)), and Student's t with n - 1 degrees of freedom; the correlation of the pairs
is printed. Seeds run on one side only are left out (and counted).

--critical C replaces the Student t quantile by C: the interval is d +- C se (e.g. Pocock's
2.453 for the last of six equally spaced looks at an overall 5 %, when the same comparison has
been looked at before).

--decide equivalence (default): exit 0 only when both are "within" (the claim "within 2 %").
--decide not-outside: exit 0 unless one is "outside" (a regression check with few seeds: it
catches a band packing that is shown to be off by more than the tolerance; it cannot show the
equivalence, and says how wide its interval is).
Prints one line per quantity and "check_multires: ok" or "check_multires: FAILED ..." (exit 1).
Bad input: exit status 2 with the reason.
"""
import argparse
import csv
import math
import sys

# Two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom, then from 40 to 1000
# (standard tables) and the normal quantile for infinitely many.
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042]
T975_TAIL = [(40, 2.021), (50, 2.009), (60, 2.000), (80, 1.990), (100, 1.984), (120, 1.980),
             (200, 1.972), (500, 1.965), (1000, 1.962)]


def t975(df):
    """Two-sided 95 % Student t quantile at the largest tabulated degrees of freedom <= df
    (never smaller than the exact quantile: the interval errs on the wide side)."""
    if math.isinf(df):  # no spread on either side (welch() returns inf)
        return 1.960
    k = max(1, int(math.floor(df)))
    if k <= 30:
        return T975[k - 1]
    return [t for n, t in [(30, T975[-1])] + T975_TAIL if n <= k][-1]


def verdict_of(rel, se, df, tol, critical=None):
    """The interval rel +- t se (Student's 95 % t at df, or +- critical se) and its verdict
    against +-tol."""
    half = (critical if critical else t975(df)) * se
    lo, hi = rel - half, rel + half
    if -tol <= lo and hi <= tol:
        verdict = "within"
    elif lo > tol or hi < -tol:
        verdict = "outside"
    else:
        verdict = "unresolved"
    return lo, hi, verdict


def welch(mu, vu, ku, mb, vb, kb, tol, critical=None):
    """Relative difference (mb - mu) / mu of two estimates with variances vu, vb from ku, kb
    values, its standard error, Welch-Satterthwaite degrees of freedom, 95 % interval (or
    +- critical standard errors), verdict."""
    rel = (mb - mu) / mu
    se = math.sqrt(vu + vb) / abs(mu)
    den = (vu * vu / (ku - 1) if ku > 1 else 0) + (vb * vb / (kb - 1) if kb > 1 else 0)
    df = (vu + vb) ** 2 / den if den > 0 else math.inf  # no spread on either side: inf
    lo, hi, verdict = verdict_of(rel, se, df, tol, critical)
    return rel, se, df, lo, hi, verdict


def compare(mu, su, nu_, mb, sb, nb, tol, critical=None):
    """Welch's test on the means mu, mb with seed spreads su, sb of nu_, nb runs."""
    return welch(mu, su * su / nu_, nu_, mb, sb * sb / nb, nb, tol, critical)


def trimmed(x, trim):
    """Yuen's (1974) trimmed mean of x, the variance of it from the winsorized sample, and the
    number of values kept; trim = 0 gives the plain mean and s^2 / n."""
    x = sorted(x)
    n = len(x)
    g = int(math.floor(trim * n))
    h = n - 2 * g
    tm = sum(x[g:n - g]) / h
    w = [min(max(v, x[g]), x[n - 1 - g]) for v in x]  # winsorized sample
    wm = sum(w) / n
    sw2 = sum((v - wm) ** 2 for v in w) / (n - 1) if n > 1 else 0.0
    d = (n - 1) * sw2 / (h * (h - 1)) if h > 1 else 0.0
    return tm, d, h


def paired(xu, xb, tol, critical=None):
    """Relative difference mean(xb) / mean(xu) - 1 of paired values, the standard error of the
    ratio estimator, n - 1 degrees of freedom, the 95 % interval (or +- critical standard
    errors), the verdict and the correlation of the pairs."""
    n = len(xu)
    mu, mb = sum(xu) / n, sum(xb) / n
    rel = mb / mu - 1
    e = [b - (1 + rel) * u for u, b in zip(xu, xb)]  # mean(e) = 0 by the choice of rel
    se = math.sqrt(sum(v * v for v in e) / (n - 1) / n) / abs(mu)
    df = n - 1
    lo, hi, verdict = verdict_of(rel, se, df, tol, critical)
    su = math.sqrt(sum((u - mu) ** 2 for u in xu))
    sb = math.sqrt(sum((b - mb) ** 2 for b in xb))
    r = sum((u - mu) * (b - mb) for u, b in zip(xu, xb)) / (su * sb) if su * sb > 0 else 0.0
    return rel, se, df, lo, hi, verdict, r


def interval_text(rel, se, df, lo, hi, verdict, tol, critical=None):
    """The common tail of a quantity's line: difference, standard error, interval, verdict."""
    what = f"interval +-{critical:g} se" if critical else "95 % interval"
    return (f"difference {100 * rel:+.2f} % (standard error {100 * se:.2f} %, "
            f"{what} {100 * lo:+.2f} … {100 * hi:+.2f} %, df {df:.1f}): {verdict} "
            f"+-{100 * tol:.1f} %")


def finish(a, results):
    """The closing line and the exit status for the (label, verdict, lo, hi) of each quantity:
    1 when one is "outside", or (--decide equivalence) not "within"."""
    failed = [f"{label} {verdict} ({100 * lo:+.2f} … {100 * hi:+.2f} %)"
              for label, verdict, lo, hi in results
              if verdict == "outside" or (a.decide == "equivalence" and verdict != "within")]
    if failed:
        print("check_multires: FAILED (" + a.decide + "): " + ", ".join(failed) +
              f", tolerance {100 * a.tolerance:.1f} %")
        return 1
    print("check_multires: ok (" + a.decide + ")")
    return 0


def main_runs(a, table):
    """The test on a runs table (one row per run): trimmed means, Yuen's interval."""
    runs = {}
    for r in table:
        if a.seeds:
            try:
                seed = int(r["seed"])
            except ValueError:
                print(f"check_multires: {a.levels_csv}: seed '{r['seed']}' is not an integer",
                      file=sys.stderr)
                return 2
            if not a.seeds[0] <= seed <= a.seeds[1]:
                continue
        runs.setdefault(r["level"], []).append(r)
    within = f" with seeds {a.seeds[0]}-{a.seeds[1]}" if a.seeds else ""
    for name in (a.uniform, a.band):
        if name not in runs:
            print(f"check_multires: {a.levels_csv}: no level '{name}'{within} "
                  f"(levels: {', '.join(runs)})", file=sys.stderr)
            return 2
        if len(runs[name]) < 2:
            print(f"check_multires: {a.levels_csv}: level '{name}' has {len(runs[name])} run"
                  f"{within} (need at least 2 for a spread)", file=sys.stderr)
            return 2
    how = f"{100 * a.trim:.0f} % trimmed means (Yuen)" if a.trim > 0 else "means"
    if a.paired:
        by_seed = {}
        for name in (a.uniform, a.band):
            by_seed[name] = {}
            for r in runs[name]:
                if r["seed"] in by_seed[name]:
                    print(f"check_multires: {a.levels_csv}: level '{name}' has seed {r['seed']} "
                          f"twice (--paired needs one run per seed and side)", file=sys.stderr)
                    return 2
                by_seed[name][r["seed"]] = r
        both = [k for k in by_seed[a.uniform] if k in by_seed[a.band]]
        if len(both) < 2:
            print(f"check_multires: {a.levels_csv}: {len(both)} seed(s){within} run on both "
                  f"sides (--paired needs at least 2)", file=sys.stderr)
            return 2
        runs = {name: [by_seed[name][k] for k in both] for name in (a.uniform, a.band)}
        left = len(by_seed[a.uniform]) + len(by_seed[a.band]) - 2 * len(both)
        how = f"paired by seed, {len(both)} pairs, {left} unpaired runs left out"
    results = []
    for label, key, unit, scale in (("P_max", "peak_force_N", "N", 1.0),
                                    ("K_IC", "kic_plane_strain_Pa_sqrt_m", "MPa m^0.5", 1e-6)):
        try:
            xu = [float(r[key]) for r in runs[a.uniform]]
            xb = [float(r[key]) for r in runs[a.band]]
        except (KeyError, ValueError) as e:
            print(f"check_multires: {a.levels_csv}: column {e} missing or not a number",
                  file=sys.stderr)
            return 2
        (mu, du, hu), (mb, db, hb) = trimmed(xu, a.trim), trimmed(xb, a.trim)
        if not mu > 0:
            print(f"check_multires: {a.levels_csv}: {label}: uniform mean {mu} (need > 0)",
                  file=sys.stderr)
            return 2
        if a.paired:
            rel, se, df, lo, hi, verdict, r = paired(xu, xb, a.tolerance, a.critical)
            print(f"{label} ({how}): uniform {mu * scale:.4g} {unit}, band {mb * scale:.4g} "
                  f"{unit}, correlation {r:+.3f}, "
                  + interval_text(rel, se, df, lo, hi, verdict, a.tolerance, a.critical))
            results.append((label, verdict, lo, hi))
            continue
        rel, se, df, lo, hi, verdict = welch(mu, du, hu, mb, db, hb, a.tolerance, a.critical)
        print(f"{label} ({how}): uniform {mu * scale:.4g} {unit} (n {len(xu)}, {hu} kept), "
              f"band {mb * scale:.4g} {unit} (n {len(xb)}, {hb} kept), "
              + interval_text(rel, se, df, lo, hi, verdict, a.tolerance, a.critical))
        results.append((label, verdict, lo, hi))
    return finish(a, results)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("levels_csv")
    ap.add_argument("uniform")
    ap.add_argument("band")
    ap.add_argument("--tolerance", type=float, default=0.02,
                    help="largest relative difference of the means (default 0.02 = the issue's 2 %%)")
    ap.add_argument("--decide", choices=("equivalence", "not-outside"), default="equivalence",
                    help="equivalence: pass only when shown within the tolerance (default); "
                         "not-outside: fail only when shown outside it")
    ap.add_argument("--trim", type=float, default=0.0,
                    help="with a runs table: fraction of the runs cut from each tail "
                         "(Yuen's trimmed means; default 0 = plain means)")
    ap.add_argument("--seeds", default=None, metavar="LO-HI",
                    help="with a runs table: only the runs with LO <= seed <= HI")
    ap.add_argument("--critical", type=float, default=None, metavar="C",
                    help="interval d +- C standard errors instead of Student's 95 %% t "
                         "(e.g. 2.453: Pocock, last of six looks)")
    ap.add_argument("--paired", action="store_true",
                    help="with a runs table: pair the runs by seed (a band carved from the "
                         "uniform packing); plain means only")
    a = ap.parse_args()
    if a.paired and a.trim > 0:
        print("check_multires: --paired works on plain means (leave out --trim)", file=sys.stderr)
        return 2
    if a.critical is not None and not 0 < a.critical < 10:
        print(f"check_multires: --critical {a.critical} is out of range (0, 10)", file=sys.stderr)
        return 2
    if a.seeds is not None:
        lo, _, hi = a.seeds.partition("-")
        try:
            a.seeds = (int(lo), int(hi))
        except ValueError:
            print(f"check_multires: --seeds '{a.seeds}' is not LO-HI (two integers, e.g. 8-227)",
                  file=sys.stderr)
            return 2
        if a.seeds[0] > a.seeds[1]:
            print(f"check_multires: --seeds {a.seeds[0]}-{a.seeds[1]}: LO is above HI",
                  file=sys.stderr)
            return 2
    if not 0 < a.tolerance < 1:
        print(f"check_multires: --tolerance {a.tolerance} is out of range (0, 1)", file=sys.stderr)
        return 2
    if not 0 <= a.trim < 0.5:
        print(f"check_multires: --trim {a.trim} is out of range [0, 0.5)", file=sys.stderr)
        return 2
    try:
        with open(a.levels_csv, newline="") as f:
            table = list(csv.DictReader(f))
        if table and "seed" in table[0]:
            return main_runs(a, table)
        for opt, given in (("--trim", a.trim > 0), ("--seeds", a.seeds is not None),
                           ("--paired", a.paired)):
            if given:
                print(f"check_multires: {opt} needs a runs table (a 'seed' column); "
                      f"{a.levels_csv} is a levels table", file=sys.stderr)
                return 2
        rows = {r["level"]: r for r in table}
    except (OSError, KeyError, csv.Error) as e:
        print(f"check_multires: {a.levels_csv}: {e}", file=sys.stderr)
        return 2
    for name in (a.uniform, a.band):
        if name not in rows:
            print(f"check_multires: {a.levels_csv}: no level '{name}' (levels: {', '.join(rows)})",
                  file=sys.stderr)
            return 2
    u, b = rows[a.uniform], rows[a.band]
    results = []
    for label, mean_key, sd_key, unit, scale in (
            ("P_max", "peak_force_mean_N", "peak_force_sd_N", "N", 1.0),
            ("K_IC", "kic_mean_Pa_sqrt_m", "kic_sd_Pa_sqrt_m", "MPa m^0.5", 1e-6)):
        try:
            mu, mb = float(u[mean_key]), float(b[mean_key])
            nu_, nb = int(u["runs"]), int(b["runs"])
            su, sb = float(u[sd_key]), float(b[sd_key])
        except (KeyError, ValueError) as e:
            print(f"check_multires: {a.levels_csv}: column {e} missing or not a number",
                  file=sys.stderr)
            return 2
        if not (mu > 0 and nu_ >= 1 and nb >= 1):
            print(f"check_multires: {a.levels_csv}: {label}: uniform mean {mu} with {nu_} runs, "
                  f"band {nb} runs (need a positive mean and at least one run each)",
                  file=sys.stderr)
            return 2
        rel, se, df, lo, hi, verdict = compare(mu, su, nu_, mb, sb, nb, a.tolerance, a.critical)
        print(f"{label}: uniform {mu * scale:.4g} {unit} (n {nu_}, sd {su * scale:.3g}), "
              f"band {mb * scale:.4g} {unit} (n {nb}, sd {sb * scale:.3g}), "
              + interval_text(rel, se, df, lo, hi, verdict, a.tolerance, a.critical))
        results.append((label, verdict, lo, hi))
    print(f"band particles {float(b['particles']):.0f} against {float(u['particles']):.0f} "
          f"({float(b['particles']) / float(u['particles']):.2f} x), wall per run "
          f"{float(b['wall_mean_s']):.1f} s against {float(u['wall_mean_s']):.1f} s")
    return finish(a, results)


if __name__ == "__main__":
    sys.exit(main())
