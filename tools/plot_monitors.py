#!/usr/bin/env python3
"""Plot a run's monitors.csv (written by `proppant run`) to PNG: flow rates per inlet/outlet and
the inlet-to-outlet pressure drop against time, and for a run with particles the sand mass per
fracture segment. Usage: plot_monitors.py RUN_DIR [OUT.png]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1].rstrip("/")
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/monitors.png"
    with open(run + "/monitors.csv") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(run + "/monitors.csv has no rows yet")
    t = [float(r["time_s"]) for r in rows]
    mass = [k for k in rows[0] if k.startswith("mass_kg_")]
    fig, axes = plt.subplots(3 if mass else 2, 1, figsize=(7, 9 if mass else 6), sharex=True)
    a, b = axes[0], axes[1]
    for key in rows[0]:
        if key.startswith("inflow_m3s_") or key.startswith("outflow_m3s_"):
            a.plot(t, [float(r[key]) * 1e6 for r in rows], label=key.split("_m3s_")[0] + " " + key.split("_m3s_")[1])
    a.set_ylabel("flow rate (mL/s)")
    a.legend()
    b.plot(t, [float(r["pressure_drop_Pa"]) for r in rows])
    b.set_ylabel("inlet - outlet pressure (Pa)")
    if mass:
        for key in mass:
            axes[2].plot(t, [float(r[key]) * 1000 for r in rows], label=key[len("mass_kg_"):])
        axes[2].set_ylabel("sand mass in segment (g)")
        axes[2].legend()
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(out)


if __name__ == "__main__":
    main()
