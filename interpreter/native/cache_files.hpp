// The files of compile mode's cache folder (native/cache_folder.hpp): new files made only
// where nothing was (O_CREAT|O_EXCL|O_NOFOLLOW, so a planted name or symbolic link is never
// written through), a private work folder per compile, and each library's size and hash in a
// side file `KEY.sum`, checked before the library is loaded (loading runs its constructors).
//
// The hash is 64-bit FNV-1a over the library's bytes. It is an integrity check (a library cut
// short by a full disk or a killed compile, or another file put in its place by mistake), not
// a security boundary: what keeps other users' files out of the cache is the folder's owner
// and mode check.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace csmp::native {

// 64-bit FNV-1a of `bytes`, continuing from `h` (the offset basis 14695981039346656037 to
// start): for each byte, h = (h XOR byte) * 1099511628211 (mod 2^64).
std::uint64_t fnv1a(std::uint64_t h, const void* bytes, std::size_t n);
constexpr std::uint64_t kFnvBasis = 14695981039346656037ull;

// A file's size and hash.
struct Digest {
    std::uint64_t size = 0;
    std::uint64_t hash = 0;
    bool operator==(const Digest& o) const { return size == o.size && hash == o.hash; }
};

// The digest of the regular file `path` (not followed if a symbolic link): nothing when it
// cannot be read.
std::optional<Digest> digest_of(const std::filesystem::path& path);

// The side file's text ("csmp-native-sum 1", "size N", "fnv1a64 HEX", one a line), and back
// (nothing when it is not that).
std::string sum_text(const Digest& d);
std::optional<Digest> parse_sum(const std::string& text);

// Creates `path` (mode 0600) holding `text`; false when anything was there already or the
// write failed (a partial file is removed).
bool write_new_file(const std::filesystem::path& path, const std::string& text);

// The whole of the regular file `path`, not followed if a symbolic link, at most `limit`
// bytes; nothing when it cannot be read or is longer.
std::optional<std::string> read_small_file(const std::filesystem::path& path, std::size_t limit);

// A new, empty folder of the user's (mode 0700) in `dir`, named `prefix` and a random
// suffix (mkdtemp): nothing when it cannot be made.
std::optional<std::filesystem::path> make_work_folder(const std::filesystem::path& dir,
                                                      const std::string& prefix);

} // namespace csmp::native
