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

// Where a result (a CSV table) is written: a file on disk (AtomicFile) or a string in memory
// (StringOutput, for the library API's hosts). Every write is checked; the first failure is
// kept and later writes do nothing.
class Output {
  public:
    virtual ~Output() = default;
    virtual void write(const char* data, std::size_t n) = 0;
    void write(const std::string& s) { write(s.data(), s.size()); }
    // Completes the output (a file: renamed onto its target); false when that failed.
    virtual bool commit() = 0;
    [[nodiscard]] virtual bool failed() const = 0;
    [[nodiscard]] virtual const std::string& error() const = 0;
};

// The output kept in memory: text() after the run.
class StringOutput final : public Output {
  public:
    void write(const char* data, std::size_t n) override { text_.append(data, n); }
    bool commit() override { return true; }
    [[nodiscard]] bool failed() const override { return false; }
    [[nodiscard]] const std::string& error() const override { return none_; }
    [[nodiscard]] const std::string& text() const { return text_; }

  private:
    std::string text_, none_;
};

// A result file written under a temporary name beside its target and renamed onto it by
// commit(), so the target is either absent or whole: never a row cut in half by a full disk,
// a kill or an interrupt. Every write is checked; the first failure is kept (error()) and
// later writes do nothing. Destroyed without commit(), the temporary is removed.
// An existing target ends as `>` would leave it (docs/semantics.md, "Result files"):
//  - one the user may not write (read-only) is refused: open() fails, nothing is replaced;
//  - the new file keeps the old one's permission bits, owner and group;
//  - a target that is not a plain regular file (a device, a FIFO, a symbolic link such as
//    /dev/stdout), has more than one name (hard links), whose owner cannot be kept (a file
//    of another user's) or whose folder the user may not write is written in place instead,
//    through `>`'s open: every name sees the new text, and a failure partway leaves a
//    partial file. temporary() is then empty.
class AtomicFile final : public Output {
  public:
    explicit AtomicFile(std::string target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // False (with error() set) when the temporary could not be made.
    [[nodiscard]] bool open();
    void write(const char* data, std::size_t n) override;
    using Output::write;
    // Flushes, closes and renames onto the target; false (error() set) when any step or any
    // earlier write failed, and then the temporary is removed and the target left as it was.
    bool commit() override;

    [[nodiscard]] bool failed() const override { return !error_.empty(); }
    // "cannot write 'out.csv': No space left on device", or "".
    [[nodiscard]] const std::string& error() const override { return error_; }
    [[nodiscard]] const std::string& target() const { return target_; }
    [[nodiscard]] const std::string& temporary() const { return temp_; }
    [[nodiscard]] std::FILE* stream() const { return file_; }

  private:
    bool open_in_place(bool create);
    void fail(const std::string& what, int err, const std::string& why = "");
    std::string target_, temp_;
    std::FILE* file_ = nullptr;
    std::string error_;
};

// Checks a stream the program writes its listing to (stdout): "" or why the last writes
// failed ("cannot write standard output: Broken pipe").
std::string stream_error(std::FILE* f, const std::string& name);

} // namespace csmp::io
