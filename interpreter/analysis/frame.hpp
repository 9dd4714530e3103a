// One frame of a model, seen from outside (issue 26): the seam that control-law analysis
// stands on. A Frame runs the deck to an operating point, then evaluates the model's
// derivatives f(x, u) and outputs y(x, u) at that TIME for any state vector x and any
// perturbation u of the analysis points, without advancing the run:
//
//   --input NAME  a perturbation du is added where NAME is computed: every reader sees
//                 NAME + du (a PARAMETER or INITIAL value is held at its value + du);
//   --open NAME   the loop is broken at NAME: every reader sees NAME0 + du (NAME0, its value
//                 at the operating point), and NAME's own computed value is an output.
//
// The overrides are instructions inserted into a private copy of the lowered DYNAMIC program
// after the operating point is reached, so a run that does no analysis pays nothing, and the
// run to the operating point is the deck's own run.
#pragma once

#include "lower/lowering.hpp"
#include "run/config.hpp"
#include "run/simulation.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace csmp::analysis {

// A request the model cannot answer (a name not in the deck, a sampled path, ...): the
// message names the variable and, where there is one, the card.
struct AnalysisError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// How an analysis point changes the model (see the header comment).
enum class PointKind { Input, Open };

class Frame {
  public:
    // `model` is copied; `points` are the --input and --open names (upper case). Throws
    // AnalysisError for a name the deck does not have, or one that is an integrator's state.
    Frame(const lower::LoweredModel& model, const std::vector<std::string>& inputs,
          const std::vector<std::string>& opens);
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

    // Runs `rc` to TIME `at` (0: just after the initial passes at TIME 0) and makes that the
    // operating point; then inserts the overrides. Throws AnalysisError when the run fails or
    // ends before `at`.
    void operating_point(const run::RunConfig& rc, double at);

    [[nodiscard]] double time() const { return time_; }
    [[nodiscard]] const std::vector<double>& states() const { return x0_; } // x at the point
    [[nodiscard]] std::vector<std::string> state_names() const;
    // The analysis points in order: the inputs, then the openings.
    [[nodiscard]] std::size_t point_count() const { return points_.size(); }

    // One evaluation at the operating point's TIME (a KEEP=0 pass: no memory moves) with
    // states `x` and perturbations `du` (one per point): the derivatives, and the values of
    // `outputs` (slots from output_slot()).
    void evaluate(const std::vector<double>& x, const std::vector<double>& du,
                  std::vector<double>& derivs, const std::vector<lower::Slot>& outputs,
                  std::vector<double>& values);
    // The slot read for an output: NAME's own, or for an opening its computed value.
    [[nodiscard]] lower::Slot output_slot(const std::string& name) const;
    // The slot of the value the opening `k` (0-based among the openings) computes.
    [[nodiscard]] lower::Slot open_output_slot(std::size_t k) const;

  private:
    struct Point {
        std::string name;
        PointKind kind;
        lower::Slot slot = 0;     // NAME
        lower::Slot du = 0;       // the perturbation
        lower::Slot held = 0;     // Open: NAME0
        lower::Slot computed = 0; // Open: NAME's computed value
        bool in_program = false;  // computed by DYNAMIC (or the prologue); else held data
    };
    void insert_overrides();

    std::unique_ptr<lower::LoweredModel> model_; // owned: the Simulator and Machine point into it
    std::unique_ptr<run::Simulator> sim_;
    std::vector<Point> points_;
    std::vector<double> base_; // the slot array at the operating point
    std::vector<double> x0_;
    double time_ = 0;
};

} // namespace csmp::analysis
