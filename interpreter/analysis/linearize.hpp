// Linearization of a continuous model at an operating point (issue 26):
//
//   x' = f(x, u),  y = g(x, u)   ->   A = df/dx, B = df/du, C = dg/dx, D = dg/du
//
// by the 4-point central difference
//   df/dz ~ (f(z-2h) - 8 f(z-h) + 8 f(z+h) - f(z+2h)) / (12 h),  h = 1e-6 * max(1, |z|)
// (truncation error h^4 f^(5)/30: below 1e-20 relative for smooth f; rounding ~ eps/h ~ 1e-10).
#pragma once

#include "analysis/frame.hpp"

#include <complex>
#include <string>
#include <vector>

namespace csmp::analysis {

using Matrix = std::vector<std::vector<double>>; // rows of columns

struct Eigenvalue {
    double re = 0, im = 0;
    double wn = 0;   // |s|
    double zeta = 0; // -re/|s| (1 for a real stable pole; 0 at |s| = 0)
    double tau = 0;  // -1/re, the time constant (+infinity when re = 0)
};

struct Linearization {
    double time = 0; // the operating point's TIME
    std::vector<std::string> states, inputs, outputs;
    Matrix A, B, C, D;
    std::vector<Eigenvalue> eigenvalues; // sorted by real part, then imaginary part
    std::vector<double> residual;        // x' at the operating point
};

// The card of the first sampled-data element of the DYNAMIC program (an IMPULS source or a
// ZHOLD), or "": its frame map is not implemented yet, so linearize refuses such decks.
std::string sampled_card(const lower::LoweredModel& m);

// Linearizes at the frame's operating point: inputs are the frame's points in order (its
// inputs, then its openings), outputs the named variables (an opening's name reads its
// computed value). Throws AnalysisError for an input that reaches no state and no output.
Linearization linearize(Frame& frame, const std::vector<std::string>& input_names,
                        const std::vector<std::string>& output_names);

// The eigenvalues of a square matrix (Eigen's real Schur form).
std::vector<Eigenvalue> eigenvalues(const Matrix& a);

// G(s) = C (sI - A)^-1 B + D at one complex frequency, entry (output i, input j).
std::complex<double> transfer(const Linearization& lin, std::size_t i, std::size_t j,
                              std::complex<double> s);

} // namespace csmp::analysis
