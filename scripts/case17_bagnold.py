#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""physics.md §4 case 17 on the model: is a steady flow of the non-overdamped preset on the rough bed Bagnold's?

The runs, the window and the criteria are fixed in docs/reproduction/case17_bagnold.md (written before the
first run). Every steady (angle, N) of study (b) (docs/REGIMES.md) is run with the `bouncy` contact law
(physics.md §2.5 item 4) on the rough bed, L = 50 R, seed 1: spin-up to t0, then the window [t0, t0 + T]. The
run must be steady over the window (K9's rule, physics.md §5), and the case passes where the window's profile
gives R^2 >= 0.95 against v_x ∝ H^1.5 - (H - h)^1.5 over [2 R, H - 2 R] and a bulk density flat within 5%
(chute.bagnold_fit, the engine's bagnoldFit).

    PYTHONPATH=build/ci/python python3 scripts/case17_bagnold.py --out docs/reproduction/case17_bagnold.json

Prints a Markdown table of the measured numbers; --out also writes them as JSON (atomically).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import chute

# Study (b)'s steady runs (docs/REGIMES.md, summary table): (angle [deg], N).
STEADY = [(8, 100), (8, 200), (8, 400), (12, 100), (12, 200), (12, 400), (16, 400)]
T0, WINDOW, BIN = 60.0, 40.0, 1.0  # spin-up and window [sqrt(R/g)], bins [R]


def steadiness(t, e):
    """K9's measures on E_tr over the window: |slope| T / mean and the relative difference of the halves."""
    t, e = np.asarray(t), np.asarray(e)
    slope = np.polyfit(t, e, 1)[0]
    mean = e.mean()
    half = len(e) // 2
    return abs(slope) * (t[-1] - t[0]) / mean, abs(e[half:].mean() - e[:half].mean()) / mean


def plug_measures(prof, fit, radius):
    """Information beyond the case: how uniform v_x is in the bulk bins, and the slip at the base."""
    h, vx, count = np.asarray(prof["h"]), np.abs(np.asarray(prof["vx"])), np.asarray(prof["count"])
    bulk = (h >= 2 * radius) & (h <= fit["surface"] - 2 * radius) & (count > 0) & np.isfinite(vx)
    if bulk.sum() < 3:
        return {}
    v = vx[bulk]
    line = np.polyfit(h[bulk], v, 1)
    res = v - np.polyval(line, h[bulk])
    ss = ((v - v.mean()) ** 2).sum()
    return {
        "vx_bulk_min": float(v.min()),
        "vx_bulk_max": float(v.max()),
        "vx_bulk_spread": float(v.max() / v.min() - 1),
        "slip_ratio": float(v[0] / v[-1]),  # v_x of the lowest bulk bin over the highest's
        "linear_r2": float(1 - (res**2).sum() / ss) if ss > 0 else -math.inf,
    }


def run_case(angle, n):
    sim = chute.Simulation.from_preset("steady-rough", n=n, angle_deg=angle)
    sim.run(time=T0, energy_interval=None)
    series = sim.copy().run(time=WINDOW, energy_interval=0.1, as_frame=False)  # the same trajectory as below
    prof = sim.profile(window=WINDOW, bin_width=BIN, as_frame=False)
    fit = chute.bagnold_fit(prof, sim.radius)
    drift, halves = steadiness(series["time"], series["translational"])
    steady = drift < 0.05 and halves < 0.05
    out = {
        "angle_deg": angle,
        "n": n,
        "t_window": [prof["t_start"], prof["t_end"]],
        "samples": prof["samples"],
        "steady": bool(steady),
        "etr_drift": float(drift),
        "etr_halves": float(halves),
        "etr_mean": float(np.mean(series["translational"])),
        "cluster_fraction_end": float(sim.clusters()["fraction"]),
        "passes": bool(steady and fit["bagnold"] and fit["flat"]),
    }
    out.update({k: fit[k] for k in ("r2", "density_spread", "bulk_density", "surface", "amplitude", "bins",
                                    "bagnold", "flat", "reason")})
    out.update(plug_measures(prof, fit, sim.radius))
    return out


def git_commit():
    """The checkout's commit, with -dirty when tracked files differ (as the engine's provenance)."""
    here = os.path.dirname(os.path.abspath(__file__))
    try:
        head = subprocess.run(["git", "-C", here, "rev-parse", "HEAD"], capture_output=True, text=True, check=True)
        dirty = subprocess.run(["git", "-C", here, "status", "--porcelain", "-uno"], capture_output=True, text=True,
                               check=True)
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def write_atomically(path, text):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".case17-")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", help="write the results as JSON here")
    args = ap.parse_args()
    rows = []
    for angle, n in STEADY:
        r = run_case(angle, n)
        rows.append(r)
        print(f"angle {angle} N {n}: steady {r['steady']} (drift {r['etr_drift']:.3f}, halves {r['etr_halves']:.3f}), "
              f"R^2 {r['r2']:.4g}, density spread {r['density_spread']:.3f}", file=sys.stderr)
    print("| angle [deg] | N | steady: drift / halves | R² (≥ 0.95) | density spread (≤ 0.05) | bins | H [R] "
          "| bulk v_x min–max [√(gR)] | slip ratio | linear R² | cluster fraction | case 17 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['angle_deg']} | {r['n']} | {'yes' if r['steady'] else 'no'}: {r['etr_drift']:.3f} / "
              f"{r['etr_halves']:.3f} | {r['r2']:.4g} | {r['density_spread']:.3f} | {r['bins']} | "
              f"{r['surface']:.1f} | {r.get('vx_bulk_min', math.nan):.3f}–{r.get('vx_bulk_max', math.nan):.3f} | "
              f"{r.get('slip_ratio', math.nan):.3f} | {r.get('linear_r2', math.nan):.3f} | "
              f"{r['cluster_fraction_end']:.2f} | {'passes' if r['passes'] else 'fails'} |")
    met = any(r["passes"] for r in rows)
    print(f"\nCase 17 on the model: {'met' if met else 'not met'} "
          f"({sum(r['passes'] for r in rows)} of {sum(r['steady'] for r in rows)} steady runs pass).")
    if args.out:
        doc = {"program": f"chute {chute.__version__}", "git_commit": git_commit(), "criteria": "docs/reproduction/case17_bagnold.md",
               "t0": T0, "window": WINDOW, "bin_width_R": BIN, "runs": rows, "met": met}
        write_atomically(args.out, json.dumps(doc, indent=1, allow_nan=True) + "\n")


if __name__ == "__main__":
    main()
