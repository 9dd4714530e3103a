// Sampled-data timing that a run's fixed step cannot represent, found before anything runs:
// IMPULS instants between two steps (skipped), PULSE widths that end between steps, DELAYs
// whose N samples need a shorter step. Each is a warning at the block's card, naming the values
// and what the run will do instead (`csmp check` prints them too).
#pragma once

#include "diag/diagnostics.hpp"
#include "lower/lowering.hpp"
#include "run/config.hpp"

#include <vector>

namespace csmp::run {

// For each run under a fixed-step method, each block whose arguments are known before the run
// (numbers written in the deck, PARAMETER/CONSTANT/INCON values) is checked against DELT and
// FINTIM (registry.hpp FixedStepCheck). A run with RunConfig::exact_samples under an RK method
// lands a step on every switching instant, so only its DELAYs are checked.
void check_sample_timing(const lower::LoweredModel& lm, const std::vector<RunConfig>& runs,
                         diag::Sink& sink);

} // namespace csmp::run
