#!/usr/bin/env python3
"""Error against run time of the fluid on the thesis T (docs/accuracy.md section "Error against
run time"): one point per measured configuration and error measure, log-log.
Usage: plot_accuracy.py RUNS.csv OUT.png

RUNS.csv columns: configuration, cells_across, simulated_s, cell_updates (of the run to
simulated_s), mlups (rate the wall time is taken at), then one column per error in percent whose
name starts with err_ (e.g. err_centre_u_pct); an empty field is a figure not measured."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_accuracy.py: {sys.argv[1]}: no rows")
    errors = [k for k in rows[0] if k.startswith("err_")]
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    markers = "os^vDx"
    xs = []
    for i, e in enumerate(errors):
        for r in rows:
            if not r[e]:
                continue
            wall_h = float(r["cell_updates"]) / (float(r["mlups"]) * 1e6) / 3600 * 20 / float(r["simulated_s"])
            xs.append(wall_h)
            ax.loglog(wall_h, abs(float(r[e])), markers[i % len(markers)], color=f"C{i}",
                      label=e[4:].replace("_pct", "").replace("_", " "))
            ax.annotate(f"{r['configuration']}, {r['cells_across']} cells", (wall_h, abs(float(r[e]))),
                        textcoords="offset points", xytext=(4, 3), fontsize=7)
    ax.set_xlim(min(xs) / 2, max(xs) * 2)
    ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("wall time of 20 s simulated (h, at the rate in the csv)")
    ax.set_ylabel("|error| against the FV (%)")
    ax.set_title("Thesis T, 0.33 m/s: fluid error against run time")
    handles, labels = ax.get_legend_handles_labels()
    seen = {}
    for h, l in zip(handles, labels):
        if l and l not in seen:
            seen[l] = h
    ax.legend(seen.values(), seen.keys(), fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()
