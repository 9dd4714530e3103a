#include "native/bounded_process.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>

#if !defined(__EMSCRIPTEN__)
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace csmp::native {

#if defined(__EMSCRIPTEN__)

ProcessOutcome run_bounded(const std::vector<std::string>&, const std::filesystem::path&,
                           const std::filesystem::path&, const ProcessBounds&) {
    return {};
}

#else

namespace {

// The child, between fork and exec: only async-signal-safe calls (the parent may have other
// threads, whose locks the child inherits held).
[[noreturn]] void exec_child(char* const* args, const char* cwd, int in, int out,
                             const ProcessBounds& b, rlim_t cpu_seconds) {
    ::setpgid(0, 0);
    if (b.megabytes > 0) {
        const rlim_t bytes = static_cast<rlim_t>(b.megabytes) << 20;
        struct rlimit as {
            bytes, bytes
        };
        ::setrlimit(RLIMIT_AS, &as);
    }
    // A backstop for a compiler orphaned by csmp's own sudden death (a second SIGINT): its CPU
    // time ends it. The deadline below is what bounds it in every other case.
    struct rlimit cpu {
        cpu_seconds, cpu_seconds
    };
    ::setrlimit(RLIMIT_CPU, &cpu);
    ::signal(SIGPIPE, SIG_DFL); // csmp ignores it; the compiler should not
    if (::chdir(cwd) != 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    for (int fd = 0; fd <= 2; ++fd)
        ::fcntl(fd, F_SETFD, 0); // dup2 onto itself keeps O_CLOEXEC
    ::execv(args[0], args);
    static const char msg[] = "csmp: cannot start the compiler (execv failed)\n";
    (void)!::write(2, msg, sizeof msg - 1);
    ::_exit(127);
}

void kill_group(pid_t pid) {
    ::kill(-pid, SIGKILL); // the group: the compiler driver and what it started
    ::kill(pid, SIGKILL);  // and the child itself, if it had not yet made its group
}

} // namespace

ProcessOutcome run_bounded(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                           const std::filesystem::path& log, const ProcessBounds& bounds) {
    ProcessOutcome outcome;
    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const std::string dir = cwd.string();
    // Opened here, not in the child: O_EXCL|O_NOFOLLOW (a planted name is never written
    // through) and O_CLOEXEC (no other child of csmp inherits them).
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out < 0 || in < 0) {
        if (out >= 0) ::close(out);
        if (in >= 0) ::close(in);
        return outcome;
    }
    const auto cpu = static_cast<rlim_t>(std::min(bounds.seconds, 1e7)) + 10;
    const pid_t pid = ::fork();
    if (pid == 0) exec_child(args.data(), dir.c_str(), in, out, bounds, cpu);
    ::close(out);
    ::close(in);
    if (pid < 0) return outcome;
    ::setpgid(pid, pid); // also here: the group exists before any kill below

    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(bounds.seconds));
    int status = 0;
    for (;;) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (r < 0 && errno != EINTR) return outcome; // cannot happen: the child is ours
        const bool cancelled = bounds.cancel && bounds.cancel->load();
        if (cancelled || std::chrono::steady_clock::now() >= deadline) {
            kill_group(pid);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            outcome.kind = cancelled ? ProcessOutcome::Cancelled : ProcessOutcome::TimedOut;
            return outcome;
        }
        // 10 ms: a compile takes a fraction of a second at least; a signal cuts it short.
        struct timespec ts {
            0, 10'000'000
        };
        ::nanosleep(&ts, nullptr);
    }
    if (WIFEXITED(status)) {
        outcome.kind = ProcessOutcome::Exited;
        outcome.code = WEXITSTATUS(status);
    } else {
        outcome.kind = ProcessOutcome::Signalled;
        outcome.code = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    }
    return outcome;
}

#endif

} // namespace csmp::native
