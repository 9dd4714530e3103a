#include "io/files.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace csmp::io {

std::optional<std::string> read_text_file(const std::string& path, std::string& why) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        why = std::strerror(errno);
        return std::nullopt;
    }
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        why = "it is a directory";
        return std::nullopt;
    }
    std::string text;
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            why = std::strerror(errno);
            ::close(fd);
            return std::nullopt;
        }
        text.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    return text;
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {}

AtomicFile::~AtomicFile() {
    if (file_) std::fclose(file_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
}

bool AtomicFile::open() {
    // A target that exists and is not a plain regular file (a device such as /dev/full, a
    // FIFO, a symbolic link such as /dev/stdout) is written in place: a rename would replace
    // the device or the link itself, not write through it.
    struct stat st {};
    if (::lstat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        file_ = std::fopen(target_.c_str(), "w");
        if (!file_) fail("cannot write", errno);
        return file_ != nullptr;
    }
    // Beside the target, so the rename stays on one file system: DIR/.NAME.PID.N.tmp, made
    // with O_EXCL (the mode is 0666 less the umask, as for any new file).
    static std::atomic<unsigned> counter{0};
    const auto slash = target_.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : target_.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target_ : target_.substr(slash + 1);
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temp_ = dir + "." + base + "." + std::to_string(::getpid()) + "." +
                std::to_string(counter++) + ".tmp";
        fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        temp_.clear();
        fail("cannot write", errno);
        return false;
    }
    file_ = ::fdopen(fd, "w");
    if (!file_) {
        fail("cannot write", errno);
        ::close(fd);
        return false;
    }
    return true;
}

void AtomicFile::fail(const std::string& what, int err) {
    if (error_.empty()) error_ = what + " '" + target_ + "': " + std::strerror(err);
}

void AtomicFile::write(const char* data, std::size_t n) {
    if (!file_ || failed()) return;
    if (std::fwrite(data, 1, n, file_) != n) fail("cannot write", errno);
}

bool AtomicFile::commit() {
    if (!file_) return false;
    if (!failed() && std::fflush(file_) != 0) fail("cannot write", errno);
    if (std::fclose(file_) != 0) fail("cannot write", errno);
    file_ = nullptr;
    if (!failed() && !temp_.empty() && ::rename(temp_.c_str(), target_.c_str()) != 0)
        fail("cannot rename the finished file onto", errno);
    if (failed()) return false;
    temp_.clear(); // renamed: nothing to remove
    return true;
}

std::string stream_error(std::FILE* f, const std::string& name) {
    errno = 0;
    if (std::fflush(f) == 0 && !std::ferror(f)) return "";
    const int err = errno;
    return "cannot write " + name + ": " + (err ? std::strerror(err) : "write error");
}

} // namespace csmp::io
