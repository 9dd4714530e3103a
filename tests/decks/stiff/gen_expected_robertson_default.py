#!/usr/bin/env python3
"""Writes robertson_default_bounds.expected.csv: ROBER (K1 = 0.04, K2 = 3E7, K3 = 1E4) at the
print times of the deck's two runs, and R3 = K2*Y2**2, by radau_reference.py (standard
library: Radau IIA, exact Jacobian, rtol 1e-11). With --check, also compares with scipy's
solve_ivp (Radau, rtol 1e-12, when scipy is there) and prints the largest relative difference."""
import os
import sys

import radau_reference as rr

RUNS = [(1, [4.0 * k for k in range(11)]), (2, [4.0e3 * k for k in range(11)])]


def reference(times):
    out, _ = rr.integrate(rr.rober_f, rr.rober_j, [1.0, 0.0, 0.0], [t for t in times if t > 0],
                          1e-11, [1e-19, 1e-24, 1e-19])
    return [(0.0, [1.0, 0.0, 0.0])] + out


def main():
    rows = ["RUN,TIME,Y1,Y2,Y3,R3"]
    table = {}
    for run, times in RUNS:
        for t, y in reference(times):
            table[(run, t)] = y
            rows.append(f"{run},{t!r},{y[0]!r},{y[1]!r},{y[2]!r},{3.0e7 * y[1] * y[1]!r}")
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "robertson_default_bounds.expected.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    if "--check" in sys.argv:
        from scipy.integrate import solve_ivp
        worst = 0.0
        for run, times in RUNS:
            s = solve_ivp(rr.rober_f, (0, times[-1]), [1.0, 0.0, 0.0], method="Radau",
                          rtol=1e-12, atol=[1e-20, 1e-24, 1e-20], t_eval=times, jac=rr.rober_j)
            for i, t in enumerate(times[1:], 1):
                for k in range(3):
                    worst = max(worst, abs(s.y[k][i] / table[(run, t)][k] - 1))
        print(f"largest relative difference from scipy Radau at rtol 1e-12: {worst:.1e}")


if __name__ == "__main__":
    main()
