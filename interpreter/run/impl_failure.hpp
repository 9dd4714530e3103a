// The message when an IMPL loop does not converge (run/impl_failure.cpp).
#pragma once

#include "lower/program.hpp"
#include "run/vm.hpp"

#include <string>

namespace csmp::run {

// At TIME `time` the loop `loop` of `y` (its IMPL statement's output) spent its iterations
// (m.failed_loop): what converges and what does not, the last iterates (m.trail_*), and the
// remedy.
std::string unconverged_loop_message(double time, const std::string& y,
                                     const lower::ImplicitLoopInfo& loop, const Machine& m);

} // namespace csmp::run
