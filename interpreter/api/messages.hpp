// Diagnostics of the stages as the API's Messages: the file and line each card came from, and
// the D11 text the CLI prints.
#pragma once

#include "api/csmp.hpp"
#include "diag/diagnostics.hpp"

namespace csmp::api {

Message to_message(const diag::Diagnostic& d, const diag::Sink& sink);

} // namespace csmp::api
