// What every generated source starts with: stdlib/inline_blocks.hpp and native/abi.hpp,
// verbatim (their #include lines of csmp headers dropped). CMake pastes them into a source
// file at configure time (cmake/native_prelude.cpp.in), so the generated code and csmp are
// compiled from the same text.
#pragma once

#include <string>

namespace csmp::native {

const std::string& prelude_text();

} // namespace csmp::native
