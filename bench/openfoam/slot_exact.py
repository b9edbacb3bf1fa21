#!/usr/bin/env python3
"""FV slot profile against the exact developed power-law solution (docs/fv-crosscheck.md):
u(y) = u_max (1 - |2y/e - 1|^((n+1)/n)), u_max = ubar (2n+1)/(n+1); dp/dx = tau_w / (e/2) with
tau_w = k gamma_w^n, gamma_w = (n+1)/n u_max / (e/2). Reads `proppant compare` lines.csv.
Usage: slot_exact.py LINES_CSV UBAR N E [K]"""
import csv
import math
import sys


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    path, ubar, n, e = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
    k = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0122
    rows = list(csv.DictReader(open(path)))
    umax = ubar * (2 * n + 1) / (n + 1)
    gw = (n + 1) / n * umax / (e / 2)
    dpdx = k * gw ** n / (e / 2)
    for name in sorted({r["line"] for r in rows if r["line"].startswith("aperture_")}):
        prof = [r for r in rows if r["line"] == name]
        err = []
        for r in prof:
            y = float(r["s_m"])
            ex = umax * (1 - abs(2 * y / e - 1) ** ((n + 1) / n))
            err.append((y, float(r["u_ref"]), ex))
        l2 = math.sqrt(sum((a - b) ** 2 for _, a, b in err) / sum(b * b for _, _, b in err))
        mx = max(abs(a - b) for _, a, b in err) / umax
        print(f"{name}: L2 {100 * l2:.3f} %, max |u - exact| / u_max {100 * mx:.3f} %")
        print("  y_mm   u_fv     u_exact")
        for y, a, b in err:
            print(f"  {y * 1e3:5.2f}  {a:.5f}  {b:.5f}")
    cl = [r for r in rows if r["line"] == "centreline"]
    s = [float(r["s_m"]) for r in cl]
    p = [float(r["p_ref_Pa"]) for r in cl]
    q = [i for i in range(len(s)) if 0.25 * s[-1] <= s[i] <= 0.75 * s[-1]]
    sx = sum(s[i] for i in q) / len(q)
    sp = sum(p[i] for i in q) / len(q)
    slope = sum((s[i] - sx) * (p[i] - sp) for i in q) / sum((s[i] - sx) ** 2 for i in q)
    print(f"dp/dx over the middle half: FV {-slope:.4g} Pa/m, exact {dpdx:.4g} Pa/m ({100 * (-slope - dpdx) / dpdx:+.3f} %)")
    print(f"wall viscosity exact {k * gw ** (n - 1):.4g} Pa s, u_max {umax:.5g} m/s")


if __name__ == "__main__":
    main()
