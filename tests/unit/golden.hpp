// Golden files for explain_test and trace_test: text compared byte for byte with a file under
// tests/golden/, rewritten instead when CSMP_UPDATE_GOLDEN=1 (then read the diff by eye).
#pragma once

#include "api/bundled_modules.hpp"
#include "io/files.hpp"
#include "pipeline/pipeline.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace csmp::test {

// The repository's root, so that decks are named by stable relative paths in golden text.
inline std::string repo_root() {
    return std::string(CSMP_DECKS_DIR) + "/../..";
}

inline void expect_golden(const std::string& relative, const std::string& actual) {
    const std::string path = repo_root() + "/tests/golden/" + relative;
    const char* update = std::getenv("CSMP_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        std::ofstream(path, std::ios::binary) << actual;
        return;
    }
    std::string expected;
    try {
        expected = read_file(path);
    } catch (const std::exception&) {
        ADD_FAILURE() << path << " is missing: run with CSMP_UPDATE_GOLDEN=1 to write it";
        return;
    }
    EXPECT_EQ(actual, expected) << "differs from tests/golden/" << relative
                                << " (CSMP_UPDATE_GOLDEN=1 rewrites it)";
}

// A deck translated as `csmp` translates it: INCLUDE files read from disk (relative to the
// repository root, as `relative` is) and the bundled native modules.
inline std::unique_ptr<pipeline::Translation> translate_file(const std::string& relative) {
    pipeline::Options o;
    o.read = [](const std::string& path, std::string& why) {
        return io::read_text_file(path[0] == '/' ? path : repo_root() + "/" + path, why);
    };
    o.native = api::bundled_module;
    return pipeline::translate(read_file(repo_root() + "/" + relative), relative, o);
}

} // namespace csmp::test
