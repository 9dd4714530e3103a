#include "io/spawn.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#if !defined(__EMSCRIPTEN__)
#include <csignal>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#endif

namespace csmp::io {

namespace {
// What a helper may say that is kept for a message: its first 64 KiB (a gnuplot that warns at
// every point must not grow csmp's memory without bound).
constexpr std::size_t kKeep = 64 * 1024;

// posix_spawn_file_actions_addchdir_np: glibc 2.29, macOS 10.15, musl 1.1.24.
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 29))
#define CSMP_SPAWN_CHDIR 1
#elif defined(__APPLE__)
#define CSMP_SPAWN_CHDIR 1
#endif
} // namespace

Spawned run_program(const std::vector<std::string>& argv, const std::string& dir) {
    Spawned s;
#if defined(__EMSCRIPTEN__)
    (void)argv;
    (void)dir;
    s.output = "programs cannot be started here";
    return s;
#else
    if (argv.empty()) {
        s.output = "no program named";
        return s;
    }
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        s.output = std::string("cannot make a pipe: ") + std::strerror(errno);
        return s;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    int err = 0;
#if defined(CSMP_SPAWN_CHDIR)
    if (!dir.empty()) err = posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
#else
    if (!dir.empty()) err = ENOSYS;
#endif
    // The child's stdin is /dev/null; its stdout and stderr the pipe's write end (dup2 clears
    // close-on-exec on 1 and 2; the pipe's own descriptors close at the exec).
    if (err == 0) err = posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    if (err == 0) err = posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    if (err == 0) err = posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    // csmp ignores SIGPIPE (a closed pipe is an error it reports); the helper gets the default.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    if (err == 0) err = posix_spawnattr_setsigdefault(&attr, &defaults);
    if (err == 0) err = posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);

    std::vector<char*> args;
    for (const auto& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    if (err == 0) err = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(fds[1]);
    if (err != 0) {
        ::close(fds[0]);
        s.output = "cannot run " + argv[0] + (dir.empty() ? "" : " in '" + dir + "'") + ": " +
                   std::strerror(err);
        return s;
    }
    s.started = true;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (s.output.size() < kKeep)
            s.output.append(buf, std::min(static_cast<std::size_t>(n), kKeep - s.output.size()));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return s;
    }
    if (WIFEXITED(status)) s.exit_code = WEXITSTATUS(status);
    return s;
#endif
}

} // namespace csmp::io
