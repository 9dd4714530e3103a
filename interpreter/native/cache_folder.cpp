#include "native/cache_folder.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#if !defined(__EMSCRIPTEN__)
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace csmp::native {

#if defined(__EMSCRIPTEN__)

std::optional<std::filesystem::path> cache_folder(const std::string&, std::string& why) {
    why = "compile mode has no cache folder in this build";
    return std::nullopt;
}

#else

namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? v : "";
}

constexpr const char* kAdvice = "name a folder of your own, mode 700, in CSMP_CACHE_DIR";

// Why the folder `path` (its stat `st`) is not to be trusted, or "".
std::string untrusted(const fs::path& path, const struct stat& st) {
    if (!S_ISDIR(st.st_mode))
        return fmt::format("the cache folder {} is not a folder", path.string());
    if (st.st_uid != ::geteuid()) {
        return fmt::format("the cache folder {} belongs to another user (uid {}); {}",
                           path.string(), st.st_uid, kAdvice);
    }
    if (st.st_mode & (S_IWGRP | S_IWOTH)) {
        return fmt::format("the cache folder {} is writable by {} (mode {:04o}); {}", path.string(),
                           (st.st_mode & S_IWOTH) ? "others" : "its group", st.st_mode & 07777,
                           kAdvice);
    }
    return "";
}

// Why a parent of `dir` lets another user replace it, or "": each parent must be the user's
// or root's, and writable by group or others only with the sticky bit (as /tmp is), under
// which no one else may rename what is the user's.
std::string unsafe_parent(const fs::path& dir) {
    std::error_code ec;
    const fs::path real = fs::canonical(dir, ec);
    if (ec)
        return fmt::format("cannot resolve the cache folder {}: {}", dir.string(), ec.message());
    for (fs::path p = real.parent_path();; p = p.parent_path()) {
        struct stat st {};
        if (::stat(p.c_str(), &st) != 0) {
            return fmt::format("cannot inspect {}: {}", p.string(), std::strerror(errno));
        }
        if (st.st_uid != ::geteuid() && st.st_uid != 0) {
            return fmt::format("the cache folder's parent {} belongs to another user (uid {}); {}",
                               p.string(), st.st_uid, kAdvice);
        }
        if ((st.st_mode & (S_IWGRP | S_IWOTH)) && !(st.st_mode & S_ISVTX)) {
            return fmt::format(
                "the cache folder's parent {} is writable by group or others without the "
                "sticky bit (mode {:04o}); {}",
                p.string(), st.st_mode & 07777, kAdvice);
        }
        if (p == p.parent_path()) return "";
    }
}

// Makes every missing folder of `dir`, outermost first, with mode 0700 (existing ones are
// left as they are); "" or why not.
std::string make_folders(const fs::path& dir) {
    std::vector<fs::path> missing;
    for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) == 0) break;
        if (errno != ENOENT) {
            return fmt::format("cannot inspect {}: {}", p.string(), std::strerror(errno));
        }
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (::mkdir(it->c_str(), 0700) != 0 && errno != EEXIST) {
            return fmt::format("cannot make the cache folder {}: {}", it->string(),
                               std::strerror(errno));
        }
    }
    return "";
}

// The per-user folder in the shared temporary folder, made 0700 if missing; any other user
// may make that name first, so it must be a real folder of the user's with no access for
// anyone else.
std::optional<fs::path> private_temp_folder(std::string& why) {
    std::error_code ec;
    const fs::path tmp = fs::temp_directory_path(ec);
    if (ec) {
        why = fmt::format("no temporary folder for the cache ({})", ec.message());
        return std::nullopt;
    }
    const fs::path base = tmp / fmt::format("csmp-{}", ::geteuid());
    if (::mkdir(base.c_str(), 0700) != 0 && errno != EEXIST) {
        why =
            fmt::format("cannot make the cache folder {}: {}", base.string(), std::strerror(errno));
        return std::nullopt;
    }
    struct stat st {};
    if (::lstat(base.c_str(), &st) != 0) {
        why = fmt::format("cannot inspect {}: {}", base.string(), std::strerror(errno));
        return std::nullopt;
    }
    if (S_ISLNK(st.st_mode)) {
        why = fmt::format("the cache folder {} is a symbolic link (another user may have made "
                          "it); {}",
                          base.string(), kAdvice);
        return std::nullopt;
    }
    if (why = untrusted(base, st); !why.empty()) return std::nullopt;
    if (st.st_mode & 077) {
        why = fmt::format("the cache folder {} is open to group or others (mode {:04o}); {}",
                          base.string(), st.st_mode & 07777, kAdvice);
        return std::nullopt;
    }
    return base / "native";
}

} // namespace

std::optional<fs::path> cache_folder(const std::string& named, std::string& why) {
    fs::path dir;
    if (!named.empty()) {
        dir = named;
    } else if (auto d = env("CSMP_CACHE_DIR"); !d.empty()) {
        dir = d;
    } else if (auto x = env("XDG_CACHE_HOME"); !x.empty()) {
        dir = fs::path(x) / "csmp" / "native";
    } else if (auto h = env("HOME"); !h.empty()) {
        dir = fs::path(h) / ".cache" / "csmp" / "native";
    } else {
        auto d = private_temp_folder(why);
        if (!d) return std::nullopt;
        dir = *d;
    }
    if (why = make_folders(dir); !why.empty()) return std::nullopt;
    struct stat st {
    }, link{};
    if (::stat(dir.c_str(), &st) != 0 || ::lstat(dir.c_str(), &link) != 0) {
        why = fmt::format("cannot inspect the cache folder {}: {}", dir.string(),
                          std::strerror(errno));
        return std::nullopt;
    }
    if (why = untrusted(dir, st); !why.empty()) return std::nullopt;
    // A symbolic link to the folder is the user's choice only when it is the user's.
    if (S_ISLNK(link.st_mode) && link.st_uid != ::geteuid()) {
        why = fmt::format("the cache folder {} is a symbolic link of another user's (uid {}); {}",
                          dir.string(), link.st_uid, kAdvice);
        return std::nullopt;
    }
    if (why = unsafe_parent(dir); !why.empty()) return std::nullopt;
    return dir;
}

#endif

} // namespace csmp::native
