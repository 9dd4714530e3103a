#!/usr/bin/env python3
"""Writes implsc_rksfx.expected.csv: X = 1 + t, Y = t + t**2/2 (closed forms) and W, the
positive root of exp(W) - W - 2 - t = 0, by Newton's method in IEEE double (standard library)."""
import math
import os

rows = ["RUN,TIME,X,W,Y"]
for k in range(5):
    t = 0.5 * k
    w = 1.5
    for _ in range(60):
        w -= (math.exp(w) - w - 2.0 - t) / (math.exp(w) - 1.0)
    rows.append(f"1,{t!r},{1.0 + t!r},{w!r},{t + t * t / 2!r}")
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "implsc_rksfx.expected.csv"), "w") as f:
    f.write("\n".join(rows) + "\n")
