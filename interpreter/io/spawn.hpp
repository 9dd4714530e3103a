// Runs a helper program (gnuplot) with no shell between csmp and it: the arguments go to
// execvp as they are, so no quote, `$(...)`, backquote or space in them is ever interpreted.
#pragma once

#include <string>
#include <vector>

namespace csmp::io {

struct Spawned {
    bool started = false; // false: the program could not be started (`output` says why)
    int exit_code = -1;   // its exit status; -1 when it did not exit normally (a signal)
    std::string output;   // what it wrote on stdout and stderr, interleaved as written
    [[nodiscard]] bool ok() const { return started && exit_code == 0; }
};

// Runs argv[0] (found on PATH when it has no '/') with `argv`, in the folder `dir` ("": the
// current one), stdin from /dev/null, and waits for it. posix_spawnp, never /bin/sh.
Spawned run_program(const std::vector<std::string>& argv, const std::string& dir = "");

} // namespace csmp::io
