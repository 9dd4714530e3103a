// Stability margins of a SISO loop from its linearization, with python-control's
// stability_margins definitions (control/margins.py):
//
//   phase crossover w180: Im L(jw) = 0 with Re L(jw) <= 0;  GM = 1/|L(j w180)|, and of several
//                         the one with the smallest |ln GM|;
//   gain crossover  wc:   |L(jw)| = 1;  PM = (arg L(j wc) in degrees mod 360) - 180, and of
//                         several the one with the smallest |PM|;
//   stability margin:     SM = min |1 + L(jw)| over the local minima of |1 + L| (w > 0);
//   delay margin (MATLAB's allmargin; python-control has none): DM = PM[rad] / wc, plus
//                         2 pi / wc when that is negative.
//
// Sign convention: the loop is opened at a variable NAME; G is the transfer from the signal
// injected into NAME's readers to NAME's computed value, and L = -G, the loop gain of a
// negative-feedback loop (a loop E = R - Y, Y = P*E opened at E has G = -P, L = P).
#pragma once

#include "analysis/linearize.hpp"

#include <optional>

namespace csmp::analysis {

struct Margins {
    std::optional<double> gain_margin, gain_margin_db, phase_crossover;
    std::optional<double> phase_margin_deg, gain_crossover, delay_margin;
    std::optional<double> stability_margin, stability_margin_frequency;
};

// `lin` has one input (the opening's injection) and one output (its computed value).
// Frequencies are searched on a logarithmic grid (200 points a decade) from 1e-4 to 1e4 times
// the range of A's eigenvalue magnitudes (1 rad/s when all are 0), then refined by bisection
// (crossings) and golden sections (minima) to 1e-13 relative.
Margins margins(const Linearization& lin);

// L(jw) = -G(jw) for the loop of `lin`.
std::complex<double> loop_gain(const Linearization& lin, double w);

} // namespace csmp::analysis
