// Runs the system compiler for compile mode with bounds: no shell (execv of an argv), in a
// process group of its own, its address space limited (RLIMIT_AS, inherited by the compiler's
// own children: cc1plus, as, ld), and waited for with a deadline and a cancel flag. When the
// deadline passes or the flag is raised the whole group is killed (SIGKILL) and reaped, so
// nothing of the compile is left running.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace csmp::native {

struct ProcessBounds {
    double seconds = 0;                        // the deadline from the start; > 0
    std::size_t megabytes = 0;                 // RLIMIT_AS of the child; 0 = the parent's own limit
    const std::atomic<bool>* cancel = nullptr; // raised: the group is killed at once
};

struct ProcessOutcome {
    enum Kind { Exited, Signalled, TimedOut, Cancelled, NotStarted } kind = NotStarted;
    int code = 0; // the exit status (Exited) or the signal (Signalled)
};

// Runs `argv` (argv[0] a path) in the folder `cwd`, stdin from /dev/null, stdout and stderr
// into the file `log` (created: it must not exist).
ProcessOutcome run_bounded(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                           const std::filesystem::path& log, const ProcessBounds& bounds);

} // namespace csmp::native
