#!/usr/bin/env python3
"""Compare a run's sampled lines with a reference's, both lines.csv files of `proppant compare`.

For a run on a lattice other than the one the reference lines were sampled on (for example a
12-cell run against the lines of a finite-volume result sampled at the 8-cell lattice, when the
finite-volume fields themselves are not at hand). The run's lines come from comparing the run
with itself (`proppant compare RUN RUN --case CASE ...`, column u_run / p_run_Pa); the
reference's from an earlier `proppant compare` (columns u_ref / p_ref_Pa).

Reports, as docs/fv-crosscheck.md defines them: the centreline velocity at each station and the
centreline pressure difference between the first and the last station (both lines interpolated
linearly in s), and per station the aperture profile's largest difference over the reference's
peak, the run's profile interpolated linearly at the reference's points (the walls, u = 0 at the
two ends of the aperture, included). That interpolation between cell centres is part of the
figure: for the concave profile it lowers the run's values by about h^2 u'' / 8 between its points.

usage: tools/compare_lines.py RUN_LINES REF_LINES [--stations 0.05,0.1,0.15]
                              [--run-drop PA --ref-drop PA] [--aperture M]
"""
import argparse
import csv
import math
import sys


def read(path, which):
    u_key, p_key = ("u_run", "p_run_Pa") if which == "run" else ("u_ref", "p_ref_Pa")
    lines = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            u, p = float(row[u_key]), float(row[p_key])
            if math.isnan(u):
                continue
            lines.setdefault(row["line"], []).append((float(row["s_m"]), float(row["y_m"]), u, p))
    if not lines:
        sys.exit(f"{path}: no finite {u_key} values (a run's lines need the run as the first argument of compare)")
    for v in lines.values():
        v.sort()
    return lines


def interp(points, s, col):
    """Linear interpolation of column col (2: u, 3: p) at s along a sorted line."""
    for a, b in zip(points, points[1:]):
        if a[0] <= s <= b[0]:
            t = (s - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
            return a[col] + t * (b[col] - a[col])
    sys.exit(f"s = {s} m lies outside the line ({points[0][0]} to {points[-1][0]} m)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_lines")
    ap.add_argument("ref_lines")
    ap.add_argument("--stations", default="0.05,0.1,0.15")
    ap.add_argument("--run-drop", type=float)
    ap.add_argument("--ref-drop", type=float)
    ap.add_argument("--aperture", type=float, default=0.008, help="aperture in m (the profile's walls)")
    a = ap.parse_args()
    run, ref = read(a.run_lines, "run"), read(a.ref_lines, "ref")
    stations = [float(s) for s in a.stations.split(",")]
    rows = []
    for s in stations:
        ur, uf = interp(run["centreline"], s, 2), interp(ref["centreline"], s, 2)
        rows.append((f"centreline u at {s:g} m (m/s)", ur, uf))
    s0, s1 = stations[0], stations[-1]
    dpr = interp(run["centreline"], s0, 3) - interp(run["centreline"], s1, 3)
    dpf = interp(ref["centreline"], s0, 3) - interp(ref["centreline"], s1, 3)
    rows.append((f"centreline p({s0:g}) - p({s1:g}) (Pa)", dpr, dpf))
    if a.run_drop is not None and a.ref_drop is not None:
        rows.append(("drop inlet to outlets (Pa)", a.run_drop, a.ref_drop))
    print(f"{'quantity':44s} {'run':>12s} {'reference':>12s} {'relative':>10s}")
    for name, r, f in rows:
        print(f"{name:44s} {r:12.6g} {f:12.6g} {100 * (r / f - 1):+9.2f} %")
    for s in stations:
        key = min((k for k in run if k.startswith("aperture_s")), key=lambda k: abs(float(k[10:]) - s), default=None)
        kref = min((k for k in ref if k.startswith("aperture_s")), key=lambda k: abs(float(k[10:]) - s), default=None)
        if key is None or kref is None or abs(float(key[10:]) - s) > 1e-9 or abs(float(kref[10:]) - s) > 1e-9:
            continue
        prof = [(0.0, 0.0, 0.0, 0.0)] + [(y, y, u, p) for (_, y, u, p) in run[key]] + [(a.aperture, a.aperture, 0.0, 0.0)]
        peak = max(u for (_, _, u, _) in ref[kref])
        worst = max(abs(interp(prof, y, 2) - u) for (_, y, u, _) in ref[kref])
        print(f"aperture profile at {s:g} m: max |du| / reference peak = {100 * worst / peak:.2f} % "
              f"(reference peak {peak:.6g} m/s, {len(run[key])} run points, {len(ref[kref])} reference points)")


if __name__ == "__main__":
    main()
