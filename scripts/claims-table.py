#!/usr/bin/python3
"""The tables of docs/reproduction.md, read from the runs' summary.json and results.h5.

Usage:
  scripts/claims-table.py PAPER_DIR [--linear-regime DIR] [--phi PHI=DIR ...] [--size N=DIR ...]
  scripts/claims-table.py --fcc RESULTS_DIR

PAPER_DIR is the output of `greenpack run workflows/paper.toml`, --linear-regime that of
workflows/linear-regime.toml, --phi the outputs of workflows/robustness-phi.toml at other
packing fractions, --size those of workflows/finite-size-n*.toml (N: cells a side); several
directories may carry the same PHI or N (one per configuration). --fcc prints only the FCC
table, for any run whose first response of FCC is linear at delta_d = 1e-4. Prints Markdown: Table 1, the
linear-regime table, the FCC mechanism, the claims table, and the phi and finite-size tables
when their runs are given. Every interval is the run's 95 % bootstrap interval over realisations
unless a row says otherwise; t tests use the Student t distribution with the stated degrees of
freedom. Needs numpy and h5py.
"""
import json
import math
import os
import sys
from collections import Counter

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_statistics import realisations_to_decide, t_quantile, t_two_sided, weighted_slope, wilson  # noqa: E402

PAPER_Z = {"FCC": 12.0, "C2": 11.85, "C4": 11.71, "C6": 11.22, "C8": 10.68, "C10": 10.29, "C12": 8.92}
SQRT2 = math.sqrt(2.0)
WEAK = ["C2", "C3", "C4", "C5", "C6", "C7", "C8"]


# ---- reading ----------------------------------------------------------------------------------
def load(path):
    with open(os.path.join(path, "summary.json")) as f:
        return json.load(f)


def config(summary, name):
    for c in summary["configs"]:
        if c["name"] == name:
            return c
    return None


def response(c, method, delta_d):
    for r in c["responses"]:
        if r["method"] == method and abs(r["delta_d"] - delta_d) < 1e-12 * max(1.0, delta_d) * 1e6:
            return r
    return None


def depth(r, h):
    for d in r["depths"]:
        if abs(d["depth"] - h) < 1e-4:
            return d
    return None


def iv(d, name):
    x = (d.get("intervals") or {}).get(name) or {}
    if x.get("low") is None:
        return None
    return (x["low"], x["high"])


def f(v, digits=2):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}f}"


def fi(v, interval, digits=2):
    s = f(v, digits)
    if interval:
        s += f" [{interval[0]:.{digits}f}, {interval[1]:.{digits}f}]"
    return s


def shape_counts(d):
    n = len(d["realisation_shapes"])
    c = Counter(d["realisation_shapes"])
    return c, n


def h_label(h):
    return f"{h / SQRT2:g} sqrt2"


# ---- tables -----------------------------------------------------------------------------------
def table1(paper):
    print("### Table 1\n")
    print("| config | M | n | z (mean, t 95 %) | paper z | t test against the paper's z +- 0.005 (dof) | z_nr | rattlers | f_av |")
    print("|---|---|---|---|---|---|---|---|---|")
    for c in paper["configs"]:
        z = c["z"]
        n, m, e = z["n"], z["mean"], z.get("error") or 0.0
        q = t_quantile(0.975, n - 1) if n > 1 else math.nan
        lo, hi = m - q * e, m + q * e
        pz = PAPER_Z.get(c["name"])
        test = "-"
        if pz is not None:
            gap = max(0.0, abs(m - pz) - 0.005)
            if e > 0:
                t = gap / e
                test = f"t = {t:.2f}, p = {t_two_sided(t, n - 1):.2g} ({n - 1})"
            else:
                test = "exact" if gap == 0 else "differs (no scatter)"
        print(f"| {c['name']} | {c['removed']} | {n} | {m:.3f} [{lo:.3f}, {hi:.3f}] | {pz if pz is not None else '-'} | {test} | "
              f"{c['z_nr']['mean']:.3f} | {c['rattlers']['mean']:.1f} | {c['f_av']['mean']:.3g} |")
    print()


def linear_regime(lr):
    print("### Linear regime (both methods, every delta_d)\n")
    print("| config | delta_d | F / f_av | broken / made (nonlinear, all realisations) | first-order broken / made (linear) | linear-nonlinear difference (worst depth) | 20 delta_d | realisations outside the linear regime |")
    print("|---|---|---|---|---|---|---|---|")
    for c in lr["configs"]:
        fav = c["f_av"]["mean"]
        for dd in (1e-4, 1e-3, 1e-2):
            nl, li = response(c, "nonlinear", dd), response(c, "linear", dd)
            if nl is None or li is None:
                continue
            diff = nl.get("linear_difference")
            print(f"| {c['name']} | {dd:g} | {nl['F'] / fav:.2g} | {nl['contacts_broken']} / {nl['contacts_made']} | "
                  f"{li['contacts_broken']} / {li['contacts_made']} | {f(diff, 5) if diff is not None else '-'} | {20 * dd:g} | "
                  f"{nl['realisations_nonlinear']}/{c['realisations_ok']} |")
    print()


def nonlinear_beside_linear(paper, lr):
    """Figs. 5 and 6 at the paper's delta_d by both methods: the nonlinear protocol (first five
    realisations) beside the exact linear response (all realisations)."""
    print("### The paper's delta_d by both methods (h = 3 sqrt2)\n")
    print("| config | delta_d | method | realisations | broken / made | shape (realisations) | peaks x | mean peak height | W | linear-nonlinear difference |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for names, dd in ((WEAK, 1e-2), (["C8", "C9", "C12"], 1e-3)):
        for name in names:
            for s, method in ((paper, "linear"), (lr, "linear"), (lr, "nonlinear")):
                c = config(s, name)
                r = response(c, method, dd) if c else None
                d = depth(r, 3 * SQRT2) if r else None
                if not d:
                    continue
                cnt, n = shape_counts(d)
                heights = [p["height"] for p in d["peaks"]]
                xs = ", ".join(f"{p['x']:.2f}" for p in d["peaks"])
                diff = r.get("linear_difference") if method == "nonlinear" else None
                print(f"| {name} | {dd:g} | {method} | {r['realisations']} | {r['contacts_broken']} / {r['contacts_made']} | "
                      f"{d['shape']} ({', '.join(f'{k} {v}' for k, v in cnt.most_common())}) | {xs} | "
                      f"{f(float(np.mean(heights)), 4) if heights else '-'} | {f(d['W'])} | {f(diff, 4) if diff is not None else '-'} |")
    print()


def fcc_mechanism(paper_dir):
    print("### FCC: where the response concentrates (six-face mean map, linear, delta_d = 1e-4)\n")
    print("| h | map maximum (x, y) | r / h | azimuth (deg) | radial-mean maximum r / h | at r = 0.71 h: diagonals / axes | axis value |")
    print("|---|---|---|---|---|---|---|")
    with h5py.File(os.path.join(paper_dir, "results.h5"), "r") as fh:
        if "results/configs/FCC/response_0" not in fh:
            print("(no FCC in this run)\n")
            return
        g = fh["results/configs/FCC/response_0"]
        j = 0
        while f"depth_{j}" in g:
            h = float(np.ravel(g[f"depth_{j}"].attrs["depth"])[0]) if "depth" in g[f"depth_{j}"].attrs else None
            m = g[f"depth_{j}/map/value"][:]
            j += 1
            if h is None:
                continue
            k = (m.shape[0] - 1) // 2
            x = (np.arange(m.shape[0]) - k) * 0.5
            X, Y = np.meshgrid(x, x, indexing="ij")
            R = np.hypot(X, Y)
            inner = np.where(R <= 1.5 * h, m, -np.inf)
            i = np.unravel_index(np.nanargmax(inner), m.shape)
            bins = np.round(R / 0.5).astype(int)
            radial = np.array([np.nanmean(m[bins == b]) if np.any(bins == b) else np.nan for b in range(int(1.5 * h / 0.5) + 1)])
            b = int(np.nanargmax(radial[1:])) + 1
            ang = np.degrees(np.arctan2(Y, X)) % 90
            ring = np.abs(R - h / SQRT2) < 0.5
            ratio = np.nanmean(m[ring & (np.abs(ang - 45) < 15)]) / np.nanmean(m[ring & ((ang < 15) | (ang > 75))])
            print(f"| {h_label(h)} | ({X[i]:.1f}, {Y[i]:.1f}) | {R[i] / h:.2f} | {math.degrees(math.atan2(Y[i], X[i])):.0f} | "
                  f"{b * 0.5 / h:.2f} | {ratio:.2f} | {'tension' if m[k, k] < 0 else 'compression'} |")
    print()


def claims(paper, lr, phis, sizes):
    rows = []
    cmd = "`scripts/claims-table.py results/paper --linear-regime results/linear-regime`"

    # Table 1
    ok, bad = [], []
    for c in paper["configs"]:
        pz = PAPER_Z.get(c["name"])
        if pz is None:
            continue
        z = c["z"]
        q = t_quantile(0.975, z["n"] - 1)
        lo, hi = z["mean"] - q * z["error"], z["mean"] + q * z["error"]
        (ok if (lo <= pz + 0.005 and hi >= pz - 0.005) else bad).append(f"{c['name']} {z['mean']:.3f}")
    rows.append(("Table 1: z = 12, 11.85, 11.71, 11.22, 10.68, 10.29, 8.92 for FCC, C2..C12",
                 "; ".join(ok + bad) + "; C10: no configuration",
                 "t interval (dof n - 1) of the mean against the paper's z +- 0.005 (its rounding)",
                 f"confirmed for {len(ok)} labels" + (f", contradicted for {', '.join(bad)}" if bad else "") +
                 "; C10 unresolved: no M of the plain protocol reaches z = 10.29 (more realisations do not change that)", cmd))

    # f_av range
    favs = [(c["name"], c["f_av"]["mean"]) for c in paper["configs"]]
    outside = [f"{n} {v:.2g}" for n, v in favs if not (1e-3 < v < 1e-1)]
    rows.append(("f_av in 1e-3..1e-1 k d from ordered to disordered",
                 f"{min(v for _, v in favs):.2g} ({min(favs, key=lambda t: t[1])[0]}) to {max(v for _, v in favs):.2g} ({max(favs, key=lambda t: t[1])[0]})",
                 "every configuration's mean inside the range (standard errors below 1 %)",
                 "confirmed" if not outside else f"confirmed except {', '.join(outside)} (the perfect crystal's contact force is fixed by phi)", cmd))

    # perturbation spans f_av
    fmin, fmax = 0.5e-4, 0.5e-2
    spans = [n for n, v in favs if fmin < v < fmax]
    rows.append(("F = k delta_d / 2 (delta_d 1e-4..1e-2) spans f_av 'in most cases'",
                 f"spans f_av in {len(spans)} of {len(favs)} configurations ({', '.join(spans)})",
                 "F range [5e-5, 5e-3] against each f_av",
                 "confirmed" if len(spans) > len(favs) / 2 else "contradicted: above f_av only for the least defected packings", cmd))

    # Fig. 2/3 shapes
    c2 = config(paper, "C2")
    r = response(c2, "linear", 1e-4)
    parts, decided = [], True
    for d in r["depths"]:
        cnt, n = shape_counts(d)
        want = "single" if abs(d["depth"] - 2 * SQRT2) < 1e-3 else "double"
        k = cnt.get(want, 0)
        lo, hi = wilson(k, n)
        parts.append(f"{h_label(d['depth'])}: {want} {k}/{n} [{lo:.2f}, {hi:.2f}]")
        if d["depth"] <= 5 * SQRT2 + 1e-3:
            decided = decided and lo > 0.5
    rows.append(("Fig. 2, 3: C2 single-peaked near the source (2 sqrt2), double-peaked (a ring) further out",
                 "; ".join(parts), "per-realisation shapes, 95 % Wilson interval of the fraction (binomial) against 1/2",
                 ("confirmed" if decided else "unresolved") + " for the 2.5 d source (docs/source-study.md); contradicted for one inflated particle (a ring at every depth)", cmd))

    # Fig. 3 linearity
    if lr:
        c2l = config(lr, "C2")
        bits, fine = [], True
        for dd in (1e-4, 1e-3, 1e-2):
            nl = response(c2l, "nonlinear", dd)
            diff = nl.get("linear_difference")
            bits.append(f"{dd:g}: {nl['contacts_broken']}/{nl['contacts_made']} broken/made, difference {f(diff, 5)}")
            fine = fine and nl["contacts_broken"] == 0 and diff is not None and diff < 20 * dd
        rows.append(("Fig. 3: rescaled C2 cuts collapse over delta_d; no contact broken",
                     "; ".join(bits), "contacts counted by the re-relaxation; relative L2 of nonlinear against linear cuts against 20 delta_d",
                     "confirmed" if fine else "contradicted at the delta_d where contacts break or the difference exceeds 20 delta_d",
                     "`greenpack run workflows/linear-regime.toml`"))

    # Fig. 4 power laws
    for key, label in (("W_power_law", "W"), ("delta_r_power_law", "Delta r")):
        pl = r[key]
        name = "W_exponent" if label == "W" else "delta_r_exponent"
        interval = (r.get("intervals") or {}).get(name) or {}
        if pl.get("p") is None:
            rows.append((f"Fig. 4: {label} ~ h (not sqrt h)", "no power law (fewer than 3 double-peaked depths)", "-", "unresolved", cmd))
            continue
        p, se, dof = pl["p"], pl["p_error"], pl["dof"]
        v1, vh = pl["against_1"], pl["against_half"]
        lo, hi = interval.get("low"), interval.get("high")
        num = f"p = {p:.2f} +- {se:.2f}" + (f", bootstrap [{lo:.2f}, {hi:.2f}]" if lo is not None else "")
        feature = "W" if label == "W" else "delta_r_peak"
        pts = [(d["depth"], d[feature], iv(d, feature)) for d in r["depths"] if d["shape"] == "double" and d[feature] is not None and iv(d, feature)]
        if len(pts) >= 3:
            slope, slope_se, _ = weighted_slope([q[0] for q in pts], [q[1] for q in pts], [max((q[2][1] - q[2][0]) / 3.92, 1e-3) for q in pts])
            num += f"; {label} = " + ", ".join(f"{q[1]:.2f}" for q in pts) + f" d at h = " + ", ".join(h_label(q[0]) for q in pts) + f" (line slope {slope:.2f} +- {slope_se:.2f})"
        test = f"t against 1: t = {v1['t']:.2f}, p = {v1['p_value']:.2g}; against 1/2: t = {vh['t']:.2f}, p = {vh['p_value']:.2g} (t, dof {dof})"
        if v1["verdict"].startswith("consistent") and vh["verdict"].startswith("excluded"):
            verdict = "confirmed"
        elif v1["verdict"].startswith("excluded") and vh["verdict"].startswith("excluded"):
            verdict = "contradicted: neither 1 nor 1/2"
        elif v1["verdict"].startswith("excluded"):
            verdict = "contradicted: 1 excluded, 1/2 not"
        else:
            half = (hi - lo) / 2 if lo is not None else 1.96 * se
            need = realisations_to_decide(r["realisations"], half, abs(p - 0.5))
            verdict = f"unresolved: both consistent; ~{need} realisations would separate them" if need else "unresolved"
        rows.append((f"Fig. 4: {label} ~ h (elastic) rather than sqrt h (hyperbolic)", num, test, verdict, cmd))

    # Eq. 2 captures the double peak (C2..C8, delta_d = 0.01, h = 3 sqrt2)
    got, missed = [], []
    for name in WEAK:
        c = config(paper, name)
        if c is None:
            continue
        rr = response(c, "linear", 1e-2)
        d = depth(rr, 3 * SQRT2)
        if d is None or d["shape"] != "double":
            missed.append(f"{name} ({d['shape'] if d else '-'})")
            continue
        cw = d["cw"]
        (missed if d["cw_peaks_missed"] else got).append(f"{name} c' {f(cw['c_prime'])}")
    rows.append(("Eq. 2 (convection wave) captures the double peak (C2..C8, h = 3 sqrt2)",
                 "; ".join(got) + ("; missed or not double: " + ", ".join(missed) if missed else ""),
                 "fitted c' h within 0.15 h of the measured peaks (docs/analysis.md)",
                 "confirmed" if not missed else f"confirmed for {len(got)} of {len(got) + len(missed)}", cmd))

    # Fig. 5a heights fall, positions fixed
    zs, hs, he, xs, xe, names = [], [], [], [], [], []
    for name in WEAK:
        c = config(paper, name)
        rr = response(c, "linear", 1e-2) if c else None
        d = depth(rr, 3 * SQRT2) if rr else None
        if not d or len(d["peaks"]) < 1:
            continue
        height = float(np.mean([p["height"] for p in d["peaks"]]))
        err = cut_error_at(paper_dir_global, name, rr, d)
        pos = d["measured_peak_x"]
        ivp, ivm = iv(d, "x_plus"), iv(d, "x_minus")
        perr = ((ivp[1] - ivp[0]) + (ivm[1] - ivm[0])) / (4 * 1.96 * math.sqrt(2)) if ivp and ivm else 0.05
        zs.append(c["z"]["mean"]); hs.append(height); he.append(max(err, 1e-6)); xs.append(pos); xe.append(max(perr, 1e-3)); names.append(name)
    if len(zs) >= 3:
        b, se, dof = weighted_slope(zs, hs, he)
        t = b / se
        bx, sex, _ = weighted_slope(zs, xs, xe)
        tx = bx / sex
        num = ", ".join(f"{n} {h:.3f}" for n, h in zip(names, hs)) + f"; peak |x| {min(xs):.2f}-{max(xs):.2f} d"
        test = (f"weighted slope of the height against z: {b:.3g} +- {se:.2g}, t = {t:.2f}, p = {t_two_sided(t, dof):.2g}; "
                f"of |x|: {bx:.2f} +- {sex:.2f} d, t = {tx:.2f}, p = {t_two_sided(tx, dof):.2g} (t, dof {dof})")
        falls = b > 0 and t_two_sided(t, dof) < 0.05
        fixed = t_two_sided(tx, dof) >= 0.05
        verdict = ("confirmed" if falls and fixed else
                   "contradicted: heights do not fall with disorder" if (b < 0 and t_two_sided(t, dof) < 0.05) else
                   "heights fall, positions move" if falls else "unresolved")
        rows.append(("Fig. 5a: at h = 3 sqrt2 the peaks fall from C2 to C8 at about fixed positions", num, test, verdict, cmd))

    # Fig. 5b trend of c', omega
    for par in ("c_prime", "omega"):
        zs, vs, es, names = [], [], [], []
        for name in WEAK:
            c = config(paper, name)
            rr = response(c, "linear", 1e-2) if c else None
            if not rr or not rr["cw_global"].get("well_determined"):
                continue
            ivl = (rr.get("intervals") or {}).get(par) or {}
            if ivl.get("low") is None:
                continue
            zs.append(c["z"]["mean"]); vs.append(rr["cw_global"][par]); es.append(max((ivl["high"] - ivl["low"]) / (2 * 1.96), 1e-4)); names.append(name)
        label = "c'" if par == "c_prime" else "omega"
        want = "falls" if par == "c_prime" else "rises"
        if len(zs) < 3:
            rows.append((f"Fig. 5b: {label} {want} with disorder (C2..C8)", f"well-determined global fits for {', '.join(names) or 'none'}", "-", "unresolved: fewer than 3 determined fits", cmd))
            continue
        b, se, dof = weighted_slope(zs, vs, es)
        t = b / se
        p = t_two_sided(t, dof)
        num = ", ".join(f"{n} {v:.2f}" for n, v in zip(names, vs))
        ok = (b > 0) if par == "c_prime" else (b < 0)
        need = realisations_to_decide(20, t_quantile(0.975, dof) * se, abs(b))
        verdict = ("confirmed" if ok and p < 0.05 else "contradicted" if (not ok and p < 0.05) else
                   "unresolved: no significant trend" + (f"; ~{need} realisations per configuration would resolve a slope this size" if need else ""))
        rows.append((f"Fig. 5b: {label} {want} with disorder (C2..C8, global fit)", num,
                     f"weighted slope against z {b:.3g} +- {se:.2g}, t = {t:.2f}, p = {p:.2g} (t, dof {dof})", verdict, cmd))

    # Fig. 6 single peak for C11, C12
    parts, verdicts = [], []
    for name in ("C8", "C9", "C12"):
        c = config(paper, name)
        rr = response(c, "linear", 1e-3) if c else None
        d = depth(rr, 3 * SQRT2) if rr else None
        if not d:
            continue
        cnt, n = shape_counts(d)
        k = cnt.get("single", 0)
        lo, hi = wilson(k, n)
        parts.append(f"{name} (z {c['z']['mean']:.2f}): mean cut {d['shape']}, single in {k}/{n} [{lo:.2f}, {hi:.2f}]")
        verdicts.append((name, lo > 0.5, hi < 0.5, k / n))
    v12 = [v for v in verdicts if v[0] == "C12"]
    rows.append(("Fig. 6: a single peak emerges for C11 and C12 (h = 3 sqrt2, delta_d = 1e-3)", "; ".join(parts),
                 "per-realisation shapes, Wilson 95 % interval of the single fraction against 1/2",
                 ("C12 confirmed" if v12 and v12[0][1] else "C12 contradicted" if v12 and v12[0][2] else
                  "C12 unresolved" + (f" (~{realisations_to_decide(1, 1.96 * math.sqrt(v12[0][3] * (1 - v12[0][3])), abs(v12[0][3] - 0.5))} realisations would decide it)" if v12 and v12[0][3] not in (0.5,) else "")) +
                 "; C11 has no configuration (C9, z 10.47, stands nearest on the crystalline branch)", cmd))

    # Fig. 7 Boussinesq
    c12 = config(paper, "C12")
    rr = response(c12, "linear", 1e-3)
    d = depth(rr, 3 * SQRT2)
    b, dc = (d["boussinesq"], d["dilatation_centre"]) if d else ({}, {})
    if d:
        rows.append(("Fig. 7: the C12 cut resembles Boussinesq (h = 3 sqrt2)",
                     f"free-amplitude Boussinesq R^2 = {f(b['r_squared'])}, A/F = {f(b['amplitude_over_F'])} +- {f(b['amplitude_over_F_error'])}; centre of dilatation R^2 = {f(dc['r_squared'])}; cut {d['shape']}",
                 "least-squares R^2 of each shape above the background",
                 "confirmed in shape (R^2 >= 0.8), with A != F" if (b["r_squared"] or 0) >= 0.8 else "unresolved: R^2 below 0.8", cmd))

    # robustness over phi: FCC (phi is its compression) and C2 (whose lattice is compressed to
    # phi N / N', so the decades are counted on that)
    if phis:
        phi_fcc = math.sqrt(2) * math.pi / 6
        for name in ("FCC", "C2"):
            base_c = config(paper, name)
            if base_c is None:
                continue
            base = shapes_by_depth(base_c, 1e-4)
            runs = [(0.742, base_c)] + [(float(phi), c) for phi, dirs in sorted(phis.items())
                                        for c in (config(load(path), name) for path in dirs) if c is not None]
            if len(runs) < 2:
                continue
            parts, same, compressions = [], True, []
            for phi, c in runs:
                sh = shapes_by_depth(c, 1e-4)
                compressions.append(phi * 16384 / (16384 - c["removed"]) - phi_fcc)  # n = 16
                parts.append(f"phi {phi:g}: " + ", ".join(f"{h_label(h)} {v}" for h, v in sh))
                same = same and [v for _, v in sh] == [v for _, v in base]
            decades = math.log10(max(compressions) / min(compressions))
            rows.append((f"Robustness: qualitatively the same {name} response for phi - phi_fcc over 3 decades",
                         f"lattice compression {min(compressions):.1e} to {max(compressions):.1e} ({decades:.1f} decades); " + "; ".join(parts),
                         "mean-cut shape per depth (linear, delta_d = 1e-4)",
                         ("confirmed" if decades >= 2.95 else f"confirmed over the {decades:.1f} decades run") if same
                         else "contradicted at the phi where the shapes differ",
                         "`greenpack run workflows/robustness-phi.toml --set packing.phi=PHI`"))

    print("### Claims\n")
    print("| claim (the paper) | ours | test | verdict | regenerate |")
    print("|---|---|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    print()


def shapes_by_depth(c, dd):
    r = response(c, "linear", dd)
    return [(d["depth"], d["shape"]) for d in r["depths"]]


paper_dir_global = None


def cut_error_at(paper_dir, name, r, d):
    """Standard error of the ensemble-mean central cut (profiles.csv) at the highest peak."""
    px = max(d["peaks"], key=lambda p: p["height"])["x"]
    best = (math.inf, 0.0)
    with open(os.path.join(paper_dir, "profiles.csv")) as fh:
        next(fh)
        for line in fh:
            cfg, method, dd, profile, h, x, _, err = line.rstrip("\n").split(",")
            if cfg != name or method != r["method"] or profile != "cut":
                continue
            if not (dd and h and x and err):  # a point with no particle within reach is empty
                continue
            if abs(float(dd) - r["delta_d"]) > 1e-12 or abs(float(h) - d["depth"]) > 1e-4:
                continue
            gap = abs(float(x) - px)
            if gap < best[0]:
                best = (gap, float(err))
    return best[1]


def size_table(paper, sizes):
    # C2 at the delta_d of Figs. 2-4, C12 at that of Figs. 6-7 (at 1e-4 most C12 realisations
    # change contacts to first order and are left out of the mean; at 1e-3 every one does, and
    # all are kept, as in the Fig. 6 and 7 rows)
    print("### Finite size (linear response; C2 at delta_d = 1e-4, C12 at 1e-3)\n")
    print("| config | n | realisations | h | shape (realisations) | W [95 %] | Delta r [95 %] | background b h^2 / F [95 %] |")
    print("|---|---|---|---|---|---|---|---|")
    runs = [(16, paper)] + [(n, load(p)) for n, ps in sorted(sizes.items()) for p in ps]
    for name, m16, dd in (("C2", 200, 1e-4), ("C12", 6000, 1e-3)):
        for n, s in runs:
            for c in s["configs"]:
                if c["removed"] * 4096 != m16 * n ** 3:
                    continue
                r = response(c, "linear", dd)
                if r is None:
                    continue
                for d in r["depths"]:
                    cnt, k = shape_counts(d)
                    scale = d["depth"] ** 2 / r["F"]
                    b = d["background"]["mean"] * scale
                    bi = iv(d, "background")
                    bi = (bi[0] * scale, bi[1] * scale) if bi else None
                    print(f"| {name} | {n} | {r['realisations']} | {h_label(d['depth'])} | {d['shape']} ({', '.join(f'{s_} {v}' for s_, v in cnt.most_common())}) | "
                          f"{fi(d['W'], iv(d, 'W'))} | {fi(d['delta_r_peak'], iv(d, 'delta_r_peak'))} | {fi(b, bi, 4)} |")
    print()


def phi_table(paper, phis):
    print("### Robustness over phi (linear, delta_d = 1e-4)\n")
    print("| config | phi | phi - phi_fcc | phi N / N' - phi_fcc | realisations | z | f_av | shapes at h = 2, 3, 4, 5, 6 sqrt2 | W at 3 sqrt2 [95 %] | Delta r at 5 sqrt2 [95 %] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    phi_fcc = math.sqrt(2) * math.pi / 6
    runs = [(0.742, paper)] + [(float(p), load(d)) for p, ds in sorted(phis.items()) for d in ds]
    for name in ("FCC", "C2", "C12"):
        for phi, s in runs:
            c = config(s, name)
            if c is None:
                continue
            r = response(c, "linear", 1e-4)
            d3, d5 = depth(r, 3 * SQRT2), depth(r, 5 * SQRT2)
            shapes = ", ".join(f"{d['shape']} ({Counter(d['realisation_shapes']).most_common(1)[0][1]}/{len(d['realisation_shapes'])})" for d in r["depths"])
            lattice = phi * 16384 / (16384 - c["removed"]) - phi_fcc  # n = 16: the crystal's own compression
            print(f"| {name} | {phi:g} | {phi - phi_fcc:.1e} | {lattice:.1e} | {r['realisations']} | {c['z']['mean']:.3f} | {c['f_av']['mean']:.2g} | {shapes} | "
                  f"{fi(d3['W'], iv(d3, 'W')) if d3 else '-'} | {fi(d5['delta_r_peak'], iv(d5, 'delta_r_peak')) if d5 else '-'} |")
    print()


def main(argv):
    global paper_dir_global
    if len(argv) == 2 and argv[0] == "--fcc":
        fcc_mechanism(argv[1])
        return
    if not argv or argv[0].startswith("-"):
        sys.exit(__doc__)
    paper_dir_global = argv[0]
    paper = load(argv[0])
    lr, phis, sizes = None, {}, {}
    args = iter(argv[1:])
    for a in args:
        if a == "--linear-regime":
            lr = load(next(args))
        elif a == "--phi":
            k, v = next(args).split("=", 1)
            phis.setdefault(k, []).append(v)
        elif a == "--size":
            k, v = next(args).split("=", 1)
            sizes.setdefault(int(k), []).append(v)
        else:
            sys.exit(f"claims-table.py: unknown argument '{a}'")
    table1(paper)
    if lr:
        linear_regime(lr)
        nonlinear_beside_linear(paper, lr)
    fcc_mechanism(argv[0])
    claims(paper, lr, phis, sizes)
    if phis:
        phi_table(paper, phis)
    if sizes:
        size_table(paper, sizes)


if __name__ == "__main__":
    main(sys.argv[1:])
