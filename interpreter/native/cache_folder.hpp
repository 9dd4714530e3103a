// Compile mode's cache folder: which one, made if missing, and trusted only when no one else
// can put a file in it (a library found there is loaded, and its constructors run as the user).
//
// The folder: the one named (TranslateOptions::compile_cache), else $CSMP_CACHE_DIR, else
// $XDG_CACHE_HOME/csmp/native, else $HOME/.cache/csmp/native, else (neither variable set)
// TMPDIR/csmp-UID/native, where csmp-UID must be a real folder (not a symbolic link) of the
// user's with no access for group or others. Missing folders are made with mode 0700; an
// existing folder's mode is never changed. A folder is refused when it is not the user's or
// group or others may write in it, and when one of its parents is writable by another user
// without the sticky bit (another user could swap the folder).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace csmp::native {

// The cache folder, ready to use; nothing, with `why` (a whole clause), when it cannot be
// made or is not to be trusted.
std::optional<std::filesystem::path> cache_folder(const std::string& named, std::string& why);

} // namespace csmp::native
