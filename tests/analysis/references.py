#!/usr/bin/python3
"""The independent answers frozen into tests/unit/analysis_*_test.cpp, from scipy/numpy.

Decks: loop.csmp (K/s around a CMPXPL, opened at E) and second_order.csmp (a unit step into
wn^2/(s^2 + 2 zeta wn s + wn^2)). Run: /usr/bin/python3 tests/analysis/references.py
"""
import numpy as np
import scipy.linalg
import scipy.optimize
import scipy.signal

np.set_printoptions(precision=17)

# --- loop.csmp: U' = K (R - Y); Y'' + 2 zeta wn Y' + wn^2 Y = U; states [U, Y, Y'] ---
K, ZETA, WN = 2.0, 0.5, 2.0
A = np.array([[0, -K, 0], [0, 0, 1], [1, -WN**2, -2 * ZETA * WN]], dtype=float)
print("loop eigenvalues (scipy.linalg.eigvals):", sorted(scipy.linalg.eigvals(A), key=lambda z: (z.real, z.imag)))
print("closed-loop poly roots:", np.roots([1, 2 * ZETA * WN, WN**2, K]))

# L(s) = K / den(s), den = s^3 + 2 zeta wn s^2 + wn^2 s: python-control's polynomial method.
den = np.poly1d([1, 2 * ZETA * WN, WN**2, 0])
L = lambda w: K / den(1j * w)
# den(jw) = (-2 zeta wn w^2) + j (wn^2 w - w^3): Im L = 0 where Im den = 0, w > 0.
w180 = [r.real for r in np.roots([-1, 0, WN**2, 0]) if abs(r.imag) < 1e-12 and r.real > 0]
w180 = [w for w in w180 if L(w).real <= 0]
gm = [1 / abs(L(w)) for w in w180]
i = int(np.argmin(np.abs(np.log(gm))))
print("gain_margin", repr(gm[i]), "db", repr(20 * np.log10(gm[i])), "phase_crossover", repr(w180[i]))
# |den(jw)|^2 = K^2: (2 zeta wn w^2)^2 + (wn^2 w - w^3)^2 - K^2 = 0, a polynomial in w.
re = np.poly1d([-2 * ZETA * WN, 0, 0])
im = np.poly1d([-1, 0, WN**2, 0])
wc = [r.real for r in (re * re + im * im - K**2).roots if abs(r.imag) < 1e-9 and r.real > 0]
pm = [np.remainder(np.angle(L(w), deg=True), 360) - 180 for w in wc]
j = int(np.argmin(np.abs(pm)))
print("phase_margin_deg", repr(pm[j]), "gain_crossover", repr(wc[j]),
      "delay_margin", repr(pm[j] * np.pi / 180 / wc[j]))
sm = scipy.optimize.minimize_scalar(lambda w: abs(1 + L(w)), bracket=(0.5, 1.5, 4.0), tol=1e-12)
print("stability_margin", repr(sm.fun), "at", repr(sm.x))

# --- second_order.csmp: step_info on the print grid (python-control's definitions) ---
Z2, W2, PRDEL, FINTIM = 0.3, 2.0, 0.05, 20.0
T = np.linspace(0, FINTIM, int(round(FINTIM / PRDEL)) + 1)
_, y = scipy.signal.step(([W2**2], [1, 2 * Z2 * W2, W2**2]), T=T)
yf = y[-1]
lo = np.nonzero(y - 0.1 * yf >= 0)[0][0]
up = np.nonzero(y - 0.9 * yf >= 0)[0][0]
out = np.nonzero(np.abs(y / yf - 1) >= 0.02)[0]
settled = out[-1] + 1
pk = np.abs(y).argmax()
print("RiseTime", repr(T[up] - T[lo]), "SettlingTime", repr(T[settled]),
      "Overshoot", repr(100 * (y.max() - abs(yf)) / yf), "Peak", repr(abs(y[pk])),
      "PeakTime", repr(T[pk]), "SteadyStateValue", repr(yf))
print("continuous: Overshoot", repr(100 * np.exp(-np.pi * Z2 / np.sqrt(1 - Z2**2))),
      "PeakTime", repr(np.pi / (W2 * np.sqrt(1 - Z2**2))))
