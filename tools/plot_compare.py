#!/usr/bin/env python3
"""Plot `proppant compare` lines (lines.csv) to PNG: the primary centreline's velocity and
pressure, and the aperture profiles at each station, run and reference overlaid.
Usage: plot_compare.py OUT_DIR [OUT.png]"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    d = sys.argv[1].rstrip("/")
    out = sys.argv[2] if len(sys.argv) > 2 else d + "/compare.png"
    lines = {}
    with open(d + "/lines.csv") as f:
        for r in csv.DictReader(f):
            lines.setdefault(r["line"], []).append({k: float(v) if k != "line" else v for k, v in r.items()})
    profiles = [k for k in lines if k.startswith("aperture_")]
    fig, ax = plt.subplots(1, 2 + len(profiles), figsize=(4 * (2 + len(profiles)), 3.6))
    cl = lines.get("centreline", [])
    s = [r["s_m"] for r in cl]
    for key, label, a in (("u", "velocity along the primary (m/s)", ax[0]), ("p", "pressure (Pa)", ax[1])):
        ref = [r[key + "_ref" if key == "u" else "p_ref_Pa"] for r in cl]
        run = [r[key + "_run" if key == "u" else "p_run_Pa"] for r in cl]
        a.plot(s, ref, "k-", label="reference")
        if not all(math.isnan(v) for v in run):
            a.plot(s, run, "r--", label="run")
        a.set_xlabel("centreline, m from the inlet")
        a.set_ylabel(label)
        a.legend()
    for a, name in zip(ax[2:], profiles):
        rows = lines[name]
        y = [r["s_m"] * 1e3 for r in rows]
        a.plot(y, [r["u_ref"] for r in rows], "ko-", label="reference")
        run = [r["u_run"] for r in rows]
        if not all(math.isnan(v) for v in run):
            a.plot(y, run, "rs--", label="run")
        a.set_xlabel("across the aperture (mm)")
        a.set_ylabel("velocity (m/s)")
        a.set_title(name.replace("aperture_s", "aperture profile at s = ") + " m")
        a.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
