#include "io/output_paths.hpp"

#include <filesystem>
#include <optional>
#include <sys/stat.h>

namespace csmp::io {

namespace fs = std::filesystem;

namespace {

// Where a path leads: an existing file or folder by device and inode, a path not made yet by
// where it would be made; nothing for a device, FIFO or socket (shared freely).
struct Place {
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
    std::string path; // when it does not exist: absolute, normalised, links resolved
    [[nodiscard]] bool operator==(const Place& o) const {
        return exists == o.exists && (exists ? dev == o.dev && ino == o.ino : path == o.path);
    }
};

// The absolute path a write to `p` would make: the folders' symbolic links resolved
// (weakly_canonical), and a dangling symbolic link followed to the file it would create.
fs::path destination(const std::string& p) {
    std::error_code ec;
    fs::path at = fs::absolute(p, ec);
    for (int hops = 0; hops < 40; ++hops) { // 40: Linux's own limit on links followed
        const auto real = fs::weakly_canonical(at, ec);
        if (ec) return at.lexically_normal();
        if (!fs::is_symlink(fs::symlink_status(real, ec))) return real;
        const auto to = fs::read_symlink(real, ec);
        if (ec) return real;
        at = to.is_absolute() ? to : real.parent_path() / to;
    }
    return at.lexically_normal();
}

std::optional<Place> place_of(const std::string& p) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return std::nullopt;
        return Place{true, st.st_dev, st.st_ino, {}};
    }
    return Place{false, 0, 0, destination(p).string()};
}

std::string describe(const NamedPath& n) {
    return n.role + " '" + n.path + "'";
}

} // namespace

std::string clashing_paths(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs,
                           const std::vector<OutputFolder>& folders) {
    struct Known {
        const NamedPath* name;
        Place place;
        bool output;
    };
    std::vector<Known> known;
    auto clash = [&](const NamedPath& n, bool output) -> std::string {
        if (n.path.empty()) return "";
        const auto p = place_of(n.path);
        if (!p) return "";
        for (const auto& k : known) {
            if (!(k.place == *p)) continue;
            if (!k.output && !output) continue; // two inputs: reading twice is harmless
            return describe(n) + " is the same file as " + describe(*k.name);
        }
        known.push_back({&n, *p, output});
        return "";
    };
    for (const auto& n : inputs) {
        if (auto why = clash(n, false); !why.empty()) return why;
    }
    for (const auto& n : outputs) {
        if (auto why = clash(n, true); !why.empty()) return why;
    }
    for (const auto& f : folders) {
        if (auto why = clash(f.folder, true); !why.empty()) return why;
    }
    // A file a folder's writer makes: a path that leads into the folder under such a name, or
    // a file of the folder under such a name (a link there) that is another path's file.
    for (const auto& f : folders) {
        if (f.folder.path.empty()) continue;
        const auto dir = place_of(f.folder.path);
        if (!dir) continue;
        for (const auto& k : known) {
            if (k.name == &f.folder) continue;
            const auto to = destination(k.name->path);
            const auto parent = place_of(to.parent_path().string());
            if (parent && *parent == *dir && f.writes(to.filename().string()))
                return describe(*k.name) + " is a file " + describe(f.folder) + " writes";
        }
        std::error_code ec;
        if (!dir->exists) continue;
        for (fs::directory_iterator it(f.folder.path, ec), end; !ec && it != end;
             it.increment(ec)) {
            const auto& e = *it;
            if (!f.writes(e.path().filename().string())) continue;
            const auto p = place_of(e.path().string());
            if (!p) continue;
            for (const auto& k : known) {
                if (k.name != &f.folder && k.place == *p)
                    return describe(*k.name) + " is the file " + e.path().string() + " that " +
                           describe(f.folder) + " writes";
            }
        }
    }
    return "";
}

} // namespace csmp::io
