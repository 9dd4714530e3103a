#include "analysis/linearize.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace csmp::analysis {

std::string sampled_card(const lower::LoweredModel& m) {
    for (const auto& s : m.switches) {
        if (s.block && s.block->name == "IMPULS") return m.statements[s.statement].card;
    }
    for (const lower::Program* p : {&m.prologue, &m.dynamic}) {
        for (std::size_t pc = 0; pc < p->code.size(); ++pc) {
            if (p->code[pc].op == lower::Op::Zhold) return m.statements[p->origin[pc]].card;
        }
    }
    return "";
}

namespace {

// The 4-point central difference of `eval` (which fills derivatives and outputs at a
// perturbed point) in one coordinate: the columns of [A; C] or [B; D].
template <class Eval>
void difference(Eval eval, double z0, std::vector<double>& df, std::vector<double>& dy) {
    const double h = 1e-6 * std::fmax(1.0, std::fabs(z0));
    std::vector<double> f[4], y[4];
    const double at[4] = {-2 * h, -h, h, 2 * h};
    for (int k = 0; k < 4; ++k)
        eval(at[k], f[k], y[k]);
    df.resize(f[0].size());
    dy.resize(y[0].size());
    // Differences first: values that do not depend on z give exactly 0 (f0 - 8 f1 + ... in
    // that order leaves a few ulps of f).
    auto d = [h](const std::vector<double>* v, std::size_t i) {
        return ((v[0][i] - v[3][i]) + 8 * (v[2][i] - v[1][i])) / (12 * h);
    };
    for (std::size_t i = 0; i < df.size(); ++i)
        df[i] = d(f, i);
    for (std::size_t i = 0; i < dy.size(); ++i)
        dy[i] = d(y, i);
}

} // namespace

Linearization linearize(Frame& frame, const std::vector<std::string>& input_names,
                        const std::vector<std::string>& output_names) {
    Linearization lin;
    lin.time = frame.time();
    lin.states = frame.state_names();
    lin.inputs = input_names;
    lin.outputs = output_names;
    std::vector<lower::Slot> out_slots;
    for (const auto& n : output_names)
        out_slots.push_back(frame.output_slot(n));
    const std::size_t n = lin.states.size(), m = frame.point_count(), p = out_slots.size();
    const std::vector<double> x0 = frame.states();
    const std::vector<double> u0(m, 0.0);
    std::vector<double> y0;
    frame.evaluate(x0, u0, lin.residual, out_slots, y0);

    lin.A.assign(n, std::vector<double>(n));
    lin.C.assign(p, std::vector<double>(n));
    lin.B.assign(n, std::vector<double>(m));
    lin.D.assign(p, std::vector<double>(m));
    std::vector<double> df, dy;
    for (std::size_t j = 0; j < n; ++j) {
        difference(
            [&](double dz, std::vector<double>& f, std::vector<double>& y) {
                std::vector<double> x = x0;
                x[j] += dz;
                frame.evaluate(x, u0, f, out_slots, y);
            },
            x0[j], df, dy);
        for (std::size_t i = 0; i < n; ++i)
            lin.A[i][j] = df[i];
        for (std::size_t i = 0; i < p; ++i)
            lin.C[i][j] = dy[i];
    }
    for (std::size_t j = 0; j < m; ++j) {
        // du is added to the input's own value: h scales with 1, as for an input at 0.
        difference(
            [&](double dz, std::vector<double>& f, std::vector<double>& y) {
                std::vector<double> u = u0;
                u[j] = dz;
                frame.evaluate(x0, u, f, out_slots, y);
            },
            0.0, df, dy);
        bool reaches = false;
        for (std::size_t i = 0; i < n; ++i)
            reaches |= (lin.B[i][j] = df[i]) != 0.0;
        for (std::size_t i = 0; i < p; ++i)
            reaches |= (lin.D[i][j] = dy[i]) != 0.0;
        // An input nothing depends on gives bit-identical passes, so exactly 0.
        if (!reaches)
            throw AnalysisError(fmt::format(
                "--input {} reaches no state and no output at TIME {} (nothing read after it "
                "depends on it there)",
                input_names[j], lin.time));
    }
    lin.eigenvalues = eigenvalues(lin.A);
    return lin;
}

std::vector<Eigenvalue> eigenvalues(const Matrix& a) {
    const auto n = static_cast<Eigen::Index>(a.size());
    Eigen::MatrixXd m(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j)
            m(i, j) = a[i][j];
    std::vector<Eigenvalue> out;
    if (n == 0) return out;
    Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
    if (es.info() != Eigen::Success) throw AnalysisError("the eigenvalues of A did not converge");
    for (Eigen::Index k = 0; k < n; ++k) {
        const std::complex<double> s = es.eigenvalues()(k);
        Eigenvalue e;
        e.re = s.real();
        e.im = s.imag();
        e.wn = std::abs(s);
        e.zeta = e.wn > 0 ? -e.re / e.wn : 0.0;
        e.tau = e.re != 0 ? -1.0 / e.re : HUGE_VAL;
        out.push_back(e);
    }
    std::sort(out.begin(), out.end(), [](const Eigenvalue& x, const Eigenvalue& y) {
        return x.re != y.re ? x.re < y.re : x.im < y.im;
    });
    return out;
}

std::complex<double> transfer(const Linearization& lin, std::size_t i, std::size_t j,
                              std::complex<double> s) {
    const auto n = static_cast<Eigen::Index>(lin.states.size());
    std::complex<double> g = lin.D[i][j];
    if (n == 0) return g;
    Eigen::MatrixXcd m(n, n);
    Eigen::VectorXcd b(n);
    for (Eigen::Index r = 0; r < n; ++r) {
        for (Eigen::Index c = 0; c < n; ++c)
            m(r, c) = (r == c ? s : 0.0) - lin.A[r][c];
        b(r) = lin.B[r][j];
    }
    const Eigen::VectorXcd x = m.partialPivLu().solve(b); // (sI - A) x = B e_j
    for (Eigen::Index r = 0; r < n; ++r)
        g += lin.C[i][r] * x(r);
    return g;
}

} // namespace csmp::analysis
