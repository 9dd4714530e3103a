// The command line's result paths checked against each other and against what it reads,
// before anything is written: `csmp run d.csmp --csv d.csmp` would replace the deck with its
// table, and `--csv X --summary X` keep only the last file. Two paths are the same file when
// they name one existing file (one device and inode: also through symbolic and hard links),
// or, for a file not made yet, one normalised absolute path (symbolic links of its folders
// resolved). Devices and FIFOs (/dev/null, /dev/stdout) may be shared: they are written
// through, never replaced.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace csmp::io {

// A path and what names it in a message: "the deck", "--csv", "INCLUDE file".
struct NamedPath {
    std::string role;
    std::string path;
};

// A folder results are written into (--plot DIR), and which of its file names it writes.
struct OutputFolder {
    NamedPath folder;
    std::function<bool(const std::string& name)> writes;
};

// "" when every output is a file of its own, else what clashes ("--csv 'd.csmp' is the deck
// 'd.csmp'"). Empty paths are skipped.
std::string clashing_paths(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs,
                           const std::vector<OutputFolder>& folders = {});

} // namespace csmp::io
