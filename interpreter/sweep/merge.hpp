// `csmp merge OUT FILE...`: the shards of a sweep (`csmp sweep --shard K/N --csv FILE`, one
// per batch job) joined into the one file a whole run would have written. The files must
// have the same header; they are put in order of their first CASE (the shards are
// contiguous slices in case order, plan.hpp), so the result is their rows in case order.
// Cases that overlap are refused; for summary files (a row per case, always), so are cases
// missing between the shards.
#pragma once

#include <string>
#include <vector>

namespace csmp::sweep {

// "" or why the files cannot be merged (nothing is written then); `io_error` says that the
// reason is a file that could not be read or written (not what the files hold).
std::string merge_files(const std::vector<std::string>& inputs, const std::string& output,
                        bool& io_error);

} // namespace csmp::sweep
