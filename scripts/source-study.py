#!/usr/bin/python3
"""Source-size study: the table and the figure of docs/source-study.md.

Usage: scripts/source-study.py R=RESULTS_DIR [R=RESULTS_DIR ...] [--svg FILE]

Each RESULTS_DIR is the output of one `greenpack run workflows/source-radius.toml
--set perturb.radius=R --out RESULTS_DIR`. Prints a Markdown table (one row per radius and
depth): the particles inflated, the shape of the ensemble-mean central cut, the per-realisation
shape counts with a 95 % Wilson interval on the fraction that has the mean's shape, the peak
positions, W and Delta r with their bootstrap 95 % intervals (from summary.json). --svg writes
the ensemble-mean central cuts (sigma h^2 / F against x / h, one panel per depth, one curve per
radius). Needs numpy and h5py.
"""
import json
import math
import os
import sys
from collections import Counter

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_statistics import wilson  # noqa: E402


def inflated_counts(results_dir, radius):
    """Particles within `radius` of the one nearest the box centre, per realisation (rattlers
    included: the response stage leaves rattlers other than the central one out, which changes
    a count by at most the few rattlers of C2)."""
    counts = []
    with h5py.File(os.path.join(results_dir, "results.h5"), "r") as f:
        files = [p.decode() if isinstance(p, bytes) else p for p in f["results/configs/C2/packing_files"][:]]
    for rel in files:
        with h5py.File(os.path.join(results_dir, rel), "r") as p:
            x = p["packing/positions"][:]
            box = float(np.ravel(p["packing"].attrs["L"])[0])
        centre = np.full(3, box / 2)
        d = x - centre
        d -= box * np.round(d / box)
        c = int(np.argmin(np.einsum("ij,ij->i", d, d)))
        s = x - x[c]
        s -= box * np.round(s / box)
        r = np.sqrt(np.einsum("ij,ij->i", s, s))
        counts.append(1 if radius == 0 else int(np.count_nonzero(r < radius)))
    return counts


def interval(d, name):
    iv = d.get("intervals", {}).get(name)
    if not iv or iv.get("low") is None:
        return ""
    return f" [{iv['low']:.2f}, {iv['high']:.2f}]"


def fmt(v):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.2f}"


def table(runs):
    print("| radius (d) | inflated | h | mean-cut shape | realisation shapes | fraction with the mean's shape (95 % Wilson) | peaks x | W [95 %] | Delta r [95 %] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for radius, path, summary in runs:
        counts = inflated_counts(path, radius)
        lo, hi = min(counts), max(counts)
        inflated = str(lo) if lo == hi else f"{lo}-{hi}"
        resp = summary["configs"][0]["responses"][0]
        for d in resp["depths"]:
            shapes = Counter(d["realisation_shapes"])
            n = len(d["realisation_shapes"])
            k = shapes.get(d["shape"], 0)
            w_lo, w_hi = wilson(k, n)
            peaks = ", ".join(f"{p['x']:.2f}" for p in d["peaks"])
            counted = ", ".join(f"{s} {c}" for s, c in shapes.most_common())
            h = d["depth"] / math.sqrt(2)
            print(f"| {radius:g} | {inflated} | {h:g} sqrt2 | {d['shape']} | {counted} | {k}/{n} [{w_lo:.2f}, {w_hi:.2f}] | "
                  f"{peaks} | {fmt(d['W'])}{interval(d, 'W')} | {fmt(d['delta_r_peak'])}{interval(d, 'delta_r_peak')} |")


def svg(runs, out):
    colours = ["#000000", "#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d"]
    depths = [d["depth"] for d in runs[0][2]["configs"][0]["responses"][0]["depths"]]
    pw, ph, ml, mt = 300, 230, 55, 30
    width, height = ml + len(depths) * (pw + 20), mt + ph + 90
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="11">',
             f'<rect width="{width}" height="{height}" fill="white"/>']
    for j, h in enumerate(depths):
        curves = []
        for radius, path, _ in runs:
            with h5py.File(os.path.join(path, "results.h5"), "r") as f:
                g = f[f"results/configs/C2/response_0/depth_{j}/cut"]
                x, v = g["x"][:] / h, g["value"][:]
            keep = np.abs(x) <= 2.0
            curves.append((radius, x[keep], v[keep]))
        vmax = max(np.nanmax(v) for _, _, v in curves)
        vmin = min(0.0, min(np.nanmin(v) for _, _, v in curves))
        x0 = ml + j * (pw + 20)
        sx = lambda x: x0 + (x + 2.0) / 4.0 * pw
        sy = lambda v: mt + ph - (v - vmin) / (vmax - vmin) * ph
        parts.append(f'<rect x="{x0}" y="{mt}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
        parts.append(f'<text x="{x0 + pw / 2}" y="{mt - 10}" text-anchor="middle">h = {h / math.sqrt(2):g} sqrt2 = {h:.2f} d</text>')
        parts.append(f'<line x1="{x0}" x2="{x0 + pw}" y1="{sy(0)}" y2="{sy(0)}" stroke="#bbbbbb"/>')
        for t in (-2, -1, 0, 1, 2):
            parts.append(f'<text x="{sx(t)}" y="{mt + ph + 14}" text-anchor="middle">{t}</text>')
        parts.append(f'<text x="{x0 + pw / 2}" y="{mt + ph + 30}" text-anchor="middle">x / h</text>')
        for t in np.linspace(vmin, vmax, 5):
            parts.append(f'<text x="{x0 - 4}" y="{sy(t) + 4}" text-anchor="end">{t:.3f}</text>')
        for i, (radius, x, v) in enumerate(curves):
            ok = np.isfinite(v)
            pts = " ".join(f"{sx(a):.1f},{sy(b):.1f}" for a, b in zip(x[ok], v[ok]))
            parts.append(f'<polyline points="{pts}" fill="none" stroke="{colours[i % len(colours)]}" stroke-width="1.4"/>')
    parts.append(f'<text x="12" y="{mt + ph / 2}" transform="rotate(-90 12 {mt + ph / 2})" text-anchor="middle">sigma h^2 / F</text>')
    for i, (radius, _, _) in enumerate(runs):
        lx = ml + i * 95
        parts.append(f'<line x1="{lx}" x2="{lx + 22}" y1="{height - 25}" y2="{height - 25}" stroke="{colours[i % len(colours)]}" stroke-width="2"/>')
        parts.append(f'<text x="{lx + 26}" y="{height - 21}">radius {radius:g} d</text>')
    parts.append("</svg>")
    with open(out, "w") as f:
        f.write("\n".join(parts) + "\n")


def main(argv):
    out_svg = None
    runs = []
    args = iter(argv)
    for a in args:
        if a == "--svg":
            out_svg = next(args)
        elif "=" in a:
            r, path = a.split("=", 1)
            with open(os.path.join(path, "summary.json")) as f:
                runs.append((float(r), path, json.load(f)))
        else:
            sys.exit(f"source-study.py: expected R=RESULTS_DIR or --svg FILE, got '{a}'")
    if not runs:
        sys.exit(__doc__)
    runs.sort(key=lambda t: t[0])
    table(runs)
    if out_svg:
        svg(runs, out_svg)


if __name__ == "__main__":
    main(sys.argv[1:])
