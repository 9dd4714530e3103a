// Replays inputs through the fuzz target without libFuzzer: `fuzz_replay FILE...` runs each
// file once (the CTest test fuzz_regressions runs every finding kept in tests/fuzz/regressions,
// so a fixed finding stays fixed in the plain and the sanitizer builds alike).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerInitialize(int*, char***);
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    LLVMFuzzerInitialize(&argc, &argv);
    int failed = 0;
    for (int k = 1; k < argc; ++k) {
        std::ifstream in(argv[k], std::ios::binary);
        if (!in) {
            std::fprintf(stderr, "fuzz_replay: cannot read %s\n", argv[k]);
            failed = 1;
            continue;
        }
        const std::string data((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        const auto start = std::chrono::steady_clock::now();
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
        const std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
        std::fprintf(stderr, "fuzz_replay: %s: %.3f s\n", argv[k], s.count());
    }
    return failed;
}
