#!/usr/bin/env python3
"""Plots a side-by-side CSV (tests/bench/lammps_side_by_side.sh) as atom-steps/s against N, log-log, as SVG.

Usage: tests/bench/plot_side_by_side.py results.csv out.svg
Standard library only; convert to PNG with `rsvg-convert out.svg -o out.png`.
"""
import csv
import math
import sys


def main(src, dst):
    rows = [r for r in csv.DictReader(line for line in open(src) if not line.startswith("#"))]
    series = [
        ("gear6_1t", "chute Gear-6, 1 thread", "#0072B2", ""),
        ("gear6_2t", "chute Gear-6, 2 threads", "#0072B2", "6,4"),
        ("verlet_1t", "chute Verlet, 1 thread", "#009E73", ""),
        ("verlet_2t", "chute Verlet, 2 threads", "#009E73", "6,4"),
        ("lammps_1r", "LAMMPS, 1 rank", "#D55E00", ""),
        ("lammps_2r", "LAMMPS, 2 ranks", "#D55E00", "6,4"),
    ]
    pts = {}
    for key, *_ in series:
        pts[key] = [(float(r["N"]), float(r[key])) for r in rows if r[key] not in ("nan", "")
                    and float(r[key]) > 0]
    xs = [p[0] for v in pts.values() for p in v]
    ys = [p[1] for v in pts.values() for p in v]
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    W, H, ml, mr, mt, mb = 760, 480, 80, 230, 40, 60
    pw, ph = W - ml - mr, H - mt - mb
    X = lambda v: ml + (math.log10(v) - x0) / (x1 - x0) * pw
    Y = lambda v: mt + ph - (math.log10(v) - y0) / (y1 - y0) * ph
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{ml + pw / 2}" y="22" text-anchor="middle" font-size="14">Atom-steps per second against N '
           f'(dense flowing chute, dt = 5e-5 s)</text>',
           f'<rect x="{ml}" y="{mt}" width="{pw}" height="{ph}" fill="none" stroke="black"/>']
    for e in range(x0, x1 + 1):
        out.append(f'<line x1="{X(10**e)}" y1="{mt}" x2="{X(10**e)}" y2="{mt + ph}" stroke="#ddd"/>')
        out.append(f'<text x="{X(10**e)}" y="{mt + ph + 18}" text-anchor="middle">1e{e}</text>')
    for e in range(y0, y1 + 1):
        out.append(f'<line x1="{ml}" y1="{Y(10**e)}" x2="{ml + pw}" y2="{Y(10**e)}" stroke="#ddd"/>')
        out.append(f'<text x="{ml - 6}" y="{Y(10**e) + 4}" text-anchor="end">1e{e}</text>')
    out.append(f'<text x="{ml + pw / 2}" y="{H - 15}" text-anchor="middle">N (disks)</text>')
    out.append(f'<text x="18" y="{mt + ph / 2}" text-anchor="middle" transform="rotate(-90 18 {mt + ph / 2})">'
               f'atom-steps/s</text>')
    for k, (key, label, color, dash) in enumerate(series):
        p = pts[key]
        if not p:
            continue
        path = " ".join(f"{X(a):.1f},{Y(b):.1f}" for a, b in p)
        out.append(f'<polyline points="{path}" fill="none" stroke="{color}" stroke-width="2" '
                   f'stroke-dasharray="{dash}"/>')
        for a, b in p:
            out.append(f'<circle cx="{X(a):.1f}" cy="{Y(b):.1f}" r="3.5" fill="{color}"/>')
        ly = mt + 20 + 22 * k
        out.append(f'<line x1="{ml + pw + 15}" y1="{ly}" x2="{ml + pw + 45}" y2="{ly}" stroke="{color}" '
                   f'stroke-width="2" stroke-dasharray="{dash}"/>')
        out.append(f'<text x="{ml + pw + 52}" y="{ly + 4}">{label}</text>')
    out.append("</svg>")
    open(dst, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_side_by_side.py results.csv out.svg")
    main(sys.argv[1], sys.argv[2])
