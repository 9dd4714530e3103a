#include "native/cache_files.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <sstream>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace csmp::native {

namespace fs = std::filesystem;

std::uint64_t fnv1a(std::uint64_t h, const void* bytes, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (std::size_t k = 0; k < n; ++k) {
        h ^= p[k];
        h *= 1099511628211ull;
    }
    return h;
}

std::string sum_text(const Digest& d) {
    return fmt::format("csmp-native-sum 1\nsize {}\nfnv1a64 {:016x}\n", d.size, d.hash);
}

std::optional<Digest> parse_sum(const std::string& text) {
    std::istringstream in(text);
    std::string magic, version, size_word, hash_word, hash_hex;
    Digest d;
    if (!(in >> magic >> version >> size_word >> d.size >> hash_word >> hash_hex)) return {};
    if (magic != "csmp-native-sum" || version != "1" || size_word != "size" ||
        hash_word != "fnv1a64" || hash_hex.size() != 16) {
        return std::nullopt;
    }
    std::size_t used = 0;
    try {
        d.hash = std::stoull(hash_hex, &used, 16);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != hash_hex.size()) return std::nullopt;
    return d;
}

#if defined(__EMSCRIPTEN__)

std::optional<Digest> digest_of(const fs::path&) {
    return std::nullopt;
}
bool write_new_file(const fs::path&, const std::string&) {
    return false;
}
std::optional<std::string> read_small_file(const fs::path&, std::size_t) {
    return std::nullopt;
}
std::optional<fs::path> make_work_folder(const fs::path&, const std::string&) {
    return std::nullopt;
}

#else

namespace {

// Opens the regular file `path` for reading, not through a symbolic link; -1 otherwise.
int open_regular(const fs::path& path, struct stat& st) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return -1;
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return -1;
    }
    return fd;
}

} // namespace

std::optional<Digest> digest_of(const fs::path& path) {
    struct stat st {};
    const int fd = open_regular(path, st);
    if (fd < 0) return std::nullopt;
    Digest d;
    d.hash = kFnvBasis;
    std::vector<char> buf(1 << 16);
    for (;;) {
        const ssize_t n = ::read(fd, buf.data(), buf.size());
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            ::close(fd);
            return std::nullopt;
        }
        if (n == 0) break;
        d.hash = fnv1a(d.hash, buf.data(), static_cast<std::size_t>(n));
        d.size += static_cast<std::uint64_t>(n);
    }
    ::close(fd);
    return d;
}

std::optional<std::string> read_small_file(const fs::path& path, std::size_t limit) {
    struct stat st {};
    const int fd = open_regular(path, st);
    if (fd < 0) return std::nullopt;
    std::string out;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0 || out.size() + static_cast<std::size_t>(n) > limit) {
            ::close(fd);
            if (n == 0) return out;
            return std::nullopt;
        }
        out.append(buf, static_cast<std::size_t>(n));
    }
}

bool write_new_file(const fs::path& path, const std::string& text) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0) return false;
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<std::size_t>(n);
    }
    const bool ok = ::close(fd) == 0 && done == text.size();
    if (!ok) ::unlink(path.c_str());
    return ok;
}

std::optional<fs::path> make_work_folder(const fs::path& dir, const std::string& prefix) {
    std::string name = (dir / (prefix + "-XXXXXX")).string();
    if (!::mkdtemp(name.data())) return std::nullopt; // mkdtemp makes it 0700
    return fs::path(name);
}

#endif

} // namespace csmp::native
