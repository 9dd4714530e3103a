// Files as the command line and the library's hosts read and write them: every failure is
// caught and named, never a silent empty deck or a half-written result.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace csmp::io {

// The whole text of a file, or nothing with the reason in `why` (the system's message, or
// "it is a directory").
std::optional<std::string> read_text_file(const std::string& path, std::string& why);

// A result file written under a temporary name beside its target and renamed onto it by
// commit(), so the target is either absent or whole: never a row cut in half by a full disk,
// a kill or an interrupt. Every write is checked; the first failure is kept (error()) and
// later writes do nothing. Destroyed without commit(), the temporary is removed. A target
// that exists but is not a plain regular file (a device, a FIFO, a symbolic link such as
// /dev/stdout) is written in place instead: temporary() is then empty.
class AtomicFile {
  public:
    explicit AtomicFile(std::string target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // False (with error() set) when the temporary could not be made.
    [[nodiscard]] bool open();
    void write(const char* data, std::size_t n);
    void write(const std::string& s) { write(s.data(), s.size()); }
    // Flushes, closes and renames onto the target; false (error() set) when any step or any
    // earlier write failed, and then the temporary is removed and the target left as it was.
    bool commit();

    [[nodiscard]] bool failed() const { return !error_.empty(); }
    // "cannot write 'out.csv': No space left on device", or "".
    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] const std::string& target() const { return target_; }
    [[nodiscard]] const std::string& temporary() const { return temp_; }
    [[nodiscard]] std::FILE* stream() const { return file_; }

  private:
    void fail(const std::string& what, int err);
    std::string target_, temp_;
    std::FILE* file_ = nullptr;
    std::string error_;
};

// Checks a stream the program writes its listing to (stdout): "" or why the last writes
// failed ("cannot write standard output: Broken pipe").
std::string stream_error(std::FILE* f, const std::string& name);

} // namespace csmp::io
