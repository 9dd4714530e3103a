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

bool AtomicFile::open_in_place(bool create) {
    const int flags = O_WRONLY | O_TRUNC | O_CLOEXEC | (create ? O_CREAT : 0);
    const int fd = ::open(target_.c_str(), flags, 0666);
    if (fd < 0) {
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

bool AtomicFile::open() {
    // A target that exists and is not a plain regular file (a device such as /dev/full, a
    // FIFO, a symbolic link such as /dev/stdout) is written in place: a rename would replace
    // the device or the link itself, not write through it.
    struct stat st {};
    const bool exists = ::lstat(target_.c_str(), &st) == 0;
    if (exists && !S_ISREG(st.st_mode)) return open_in_place(true);
    if (exists) {
        // What `>` could not write is not replaced either (a rename needs only the folder's
        // permission): a read-only result stays as it is. AT_EACCESS: the effective user, as
        // open(2) checks it.
        if (::faccessat(AT_FDCWD, target_.c_str(), W_OK, AT_EACCESS) != 0) {
            fail("cannot write", errno, " (csmp does not replace a file it may not write)");
            return false;
        }
        // Another name for the same file (a hard link) keeps seeing what `>` would give it.
        if (st.st_nlink > 1) return open_in_place(false);
    }
    // Beside the target, so the rename stays on one file system: DIR/.NAME.PID.N.tmp, made
    // with O_EXCL. A new file's mode is 0666 less the umask, as for any new file; over an old
    // one the temporary starts as 0600 (never readable by more users than the old file) and
    // gets the old file's owner, group and permission bits before anything is written.
    static std::atomic<unsigned> counter{0};
    const auto slash = target_.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : target_.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target_ : target_.substr(slash + 1);
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
        temp_ = dir + "." + base + "." + std::to_string(::getpid()) + "." +
                std::to_string(counter++) + ".tmp";
        fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW,
                    exists ? 0600 : 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        const int err = errno;
        temp_.clear();
        // A file the user may write in a folder the user may not: `>` writes it, so do we.
        if (exists && err == EACCES) return open_in_place(false);
        fail("cannot write", err);
        return false;
    }
    if (exists) {
        struct stat made {};
        bool kept = ::fstat(fd, &made) == 0;
        // chown first: it clears set-user-ID bits, and the permission bits come after. Only
        // root may give a file away; a user's own file in a set-group-ID folder may need its
        // group back. When the owner cannot be kept, the file is written in place instead.
        if (kept && (made.st_uid != st.st_uid || made.st_gid != st.st_gid))
            kept = ::fchown(fd, st.st_uid, st.st_gid) == 0;
        // The permission bits only: set-user-ID and set-group-ID are dropped, as a write
        // through `>` drops them.
        if (kept) kept = ::fchmod(fd, st.st_mode & 0777) == 0;
        if (!kept) {
            ::close(fd);
            ::unlink(temp_.c_str());
            temp_.clear();
            return open_in_place(false);
        }
    }
    file_ = ::fdopen(fd, "w");
    if (!file_) {
        fail("cannot write", errno);
        ::close(fd);
        return false;
    }
    return true;
}

void AtomicFile::fail(const std::string& what, int err, const std::string& why) {
    if (error_.empty()) error_ = what + " '" + target_ + "': " + std::strerror(err) + why;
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
