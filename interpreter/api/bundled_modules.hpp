// Native modules linked into csmp, which a deck asks for with `*CSMP NATIVE name`
// (cards/include.hpp): the F/A-18 listing's gain schedules (models/fa18/schedules).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace csmp::api {

// Registers the bundled module `name` (upper case) once; the names of its functions, or
// nothing when csmp has no module of that name. Safe to call from several threads.
std::optional<std::vector<std::string>> bundled_module(const std::string& name);

} // namespace csmp::api
