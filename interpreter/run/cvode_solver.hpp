// SUNDIALS CVODE behind a small interface (decisions.md D4: METHOD STIFF = CVODE BDF with a
// dense Newton solver; the extension CVADAMS = CVODE Adams-Moulton with fixed-point iteration).
//
// The model is seen only through `CvodeModel`: derivatives, FINISH root functions and the
// error weights w_i = 1/(s*(RELERR_i*|y_i| + ABSERR_i)), so CSMP's per-integrator bounds, scaled
// by s = kCvodeBoundScale (run/cvode_run.cpp), are CVODE's local error test
// sqrt(mean((e_i*w_i)^2)) <= 1.
// One internal step per call (CV_ONE_STEP) never passes the stop time it is given: the run
// loop sees every accepted step (for its KEEP=1 pass) and lands exactly on output times and
// switching instants. Builds against SUNDIALS 6.x (Debian 12) and 7.x.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace csmp::run {

class CvodeModel {
  public:
    virtual ~CvodeModel() = default;
    // dy/dt at (t, y). 0 = ok, > 0 = recoverable (CVODE retries a smaller step), < 0 = fatal.
    virtual int derivatives(double t, const double* y, double* dydt) = 0;
    // FINISH conditions as functions whose zero crossing ends the run.
    virtual int roots(double t, const double* y, double* g) = 0;
    // w_i = 1 / (s*(RELERR_i*|y_i| + ABSERR_i)), s = kCvodeBoundScale (run/cvode_run.cpp);
    // < 0 when a weight is not positive.
    virtual int weights(const double* y, double* w) = 0;
};

struct CvodeCounters {
    long steps = 0, rhs = 0, rhs_for_jacobian = 0, jacobians = 0, nonlinear_iterations = 0;
    long error_test_failures = 0, convergence_failures = 0, root_evaluations = 0;
    long restarts = 0; // CVodeReInit at switching instants
};

class CvodeSolver {
  public:
    enum class Kind { Bdf, Adams };
    enum class Result { Step, Stop, Root, Failed };

    CvodeSolver(Kind kind, std::size_t n, CvodeModel& model);
    ~CvodeSolver();
    CvodeSolver(const CvodeSolver&) = delete;
    CvodeSolver& operator=(const CvodeSolver&) = delete;

    // The problem from (t0, y0): `roots` FINISH functions, steps within [hmin, hmax] (hmin 0:
    // none), first step `h0` (0: CVODE's estimate). Returns an error text or "".
    std::string start(double t0, const double* y0, int roots, double hmin, double hmax, double h0);
    // After a discontinuity at t: the history is dropped, order 1 again (CVodeReInit).
    std::string restart(double t, const double* y);
    // One internal step towards `stop`, never past it. `t` and `y` receive the new point
    // (exactly `stop` when Result::Stop, the crossing when Result::Root).
    Result step(double stop, double& t, double* y);

    [[nodiscard]] const std::string& error() const { return error_; }
    // The state whose weighted local error estimate is largest (for a failure message).
    [[nodiscard]] std::size_t worst_state() const;
    [[nodiscard]] double last_step() const;
    // After Result::Root: the first FINISH function that crossed zero.
    [[nodiscard]] int found_root() const;
    // Since start(), over every restart.
    [[nodiscard]] CvodeCounters counters() const;

  private:
    [[nodiscard]] CvodeCounters since_restart() const;
    CvodeCounters before_; // CVodeReInit zeroes CVODE's counters: those before the last one
    struct Impl;
    std::unique_ptr<Impl> p_;
    std::string error_;
};

} // namespace csmp::run
