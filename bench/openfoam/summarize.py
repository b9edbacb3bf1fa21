#!/usr/bin/env python3
"""Mesh-convergence table of the FV runs (docs/fv-crosscheck.md): reads RUN/compare/summary.csv
(written by `proppant compare CASE RUN/VTK`) and RUN/log.simpleFoam of each run directory given,
prints a Markdown table and writes a CSV. Usage: summarize.py OUT.csv RUN_DIR..."""
import csv
import os
import re
import sys

KEYS = [
    ("pressure drop inlets - outlets", "dp_Pa"),
    ("outflow share wing_south", "share_south_pct"),
    ("centreline p(0.05) - p(0.15)", "dp_centre_Pa"),
    ("centreline u at s = 0.05 m", "u_c_0.05"),
    ("centreline u at s = 0.1 m", "u_c_0.10"),
    ("centreline u at s = 0.15 m", "u_c_0.15"),
    ("aperture_s0.1 peak", "peak_0.10"),
]


def log_info(d):
    it, conv, res, clock, cpu = "", "no", {}, "", ""
    try:
        text = open(os.path.join(d, "log.simpleFoam")).read()
    except OSError:
        return it, conv, res, clock, cpu
    times = re.findall(r"^Time = (\S+)", text, re.M)
    it = times[-1] if times else ""
    conv = "yes" if "SIMPLE solution converged" in text else "no"
    for f in ("Ux", "Uy", "Uz", "p"):
        m = re.findall(r"Solving for %s, Initial residual = ([^,]+)," % f, text)
        res[f] = m[-1] if m else ""
    m = re.findall(r"ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", text)
    if m:
        cpu, clock = m[-1]
    return it, conv, res, clock, cpu


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rows = []
    for d in sys.argv[2:]:
        q = {}
        with open(os.path.join(d, "compare", "summary.csv")) as f:
            for r in csv.DictReader(f):
                q[r["quantity"]] = float(r["reference"])
        lines = list(csv.DictReader(open(os.path.join(d, "compare", "lines.csv"))))
        prof = [float(r["u_ref"]) for r in lines if r["line"] == "aperture_s0.1"]
        it, conv, res, clock, cpu = log_info(d)
        exp = open(os.path.join(d, "log.export")).read() if os.path.exists(os.path.join(d, "log.export")) else ""
        cells = re.search(r"(\d+) cells", exp)
        row = {"run": os.path.basename(d.rstrip("/")), "cells": cells.group(1) if cells else "", "iterations": it,
               "converged": conv, "res_p": res.get("p", ""), "res_Ux": res.get("Ux", ""),
               "cpu_s": cpu, "wall_s": clock}
        for k, short in KEYS:
            row[short] = q.get(k, float("nan"))
        for i, v in enumerate(prof[:4]):
            row["prof_%.1fmm" % (0.5 + i)] = v
        rows.append(row)
    keys = list(rows[0].keys())
    with open(sys.argv[1], "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(rows)
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for r in rows:
        print("| " + " | ".join(("%.5g" % r[k]) if isinstance(r[k], float) else str(r[k]) for k in keys) + " |")


if __name__ == "__main__":
    main()
