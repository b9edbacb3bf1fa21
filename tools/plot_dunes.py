#!/usr/bin/env python3
"""Plot the dune profiles of a coupled run (written by `proppant run`): h(s) of each fracture
segment at a few times, the dune maximum against time, and the particle counts and zones.
Usage: plot_dunes.py RUN_DIR [OUT.png]   (reads RUN_DIR/dune_profiles.csv and monitors.csv)"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1].rstrip("/")
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/dunes.png"
    prof = defaultdict(lambda: defaultdict(list))  # segment -> time -> [(s, h)]
    with open(run + "/dune_profiles.csv") as f:
        for r in csv.DictReader(f):
            prof[r["segment"]][float(r["time_s"])].append(
                (float(r["s_m"]), float(r["h_m"]), float(r.get("h_deposit_m", r["h_m"]))))
    with open(run + "/monitors.csv") as f:
        rows = list(csv.DictReader(f))
    if not prof or not rows:
        sys.exit(run + ": no monitor rows yet")
    segs = list(prof)
    fig, axes = plt.subplots(len(segs) + 2, 1, figsize=(8, 2.6 * (len(segs) + 2)))
    cmap = plt.get_cmap("viridis")
    for ax, seg in zip(axes, segs):
        times = sorted(prof[seg])
        pick = times[:: max(1, len(times) // 8)]
        if times[-1] not in pick:
            pick.append(times[-1])
        for t in pick:
            s, h, hd = zip(*sorted(prof[seg][t]))
            c = cmap(t / max(times[-1], 1e-12))
            ax.plot([x * 100 for x in s], [y * 1000 for y in h], color=c, label="%.2f s" % t)
            ax.plot([x * 100 for x in s], [y * 1000 for y in hd], ":", color=c)
        ax.set_title("segment '%s': resting bed h(s) (solid), bed + rolling layer (dotted)" % seg)
        ax.set_xlabel("s along the segment (cm)")
        ax.set_ylabel("bed height (mm)")
        ax.legend(fontsize=7, ncol=5)
    t = [float(r["time_s"]) for r in rows]
    ax = axes[len(segs)]
    for seg in segs:
        ax.plot(t, [float(r["dune_max_m_" + seg]) * 1000 for r in rows], label="max h (bed), " + seg)
        if "deposit_max_m_" + seg in rows[0]:
            ax.plot(t, [float(r["deposit_max_m_" + seg]) * 1000 for r in rows], ":",
                    label="max h (bed + rolling), " + seg)
    ax.set_ylabel("dune maximum (mm)")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=8)
    ax = axes[len(segs) + 1]
    for key, lab in (("injected", "injected"), ("inside", "inside"), ("bed", "resting bed"),
                     ("rolling", "rolling layer"), ("suspended", "suspended")):
        ax.plot(t, [float(r[key]) for r in rows], label=lab)
    for key in rows[0]:
        if key.startswith("removed_"):
            ax.plot(t, [float(r[key]) for r in rows], "--", label=key.replace("_", " "))
    ax.set_ylabel("DEM particles (parcels)")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(out)


if __name__ == "__main__":
    main()
