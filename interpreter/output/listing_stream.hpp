// The listing (print tables, printer plots) as a checked stream: the first failed write is
// remembered with its reason, so a closed pipe (`csmp run DECK | head`) or a full disk under
// stdout ends the run with exit 74 instead of being lost silently.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace csmp::output {

class ListingStream {
  public:
    explicit ListingStream(std::FILE* f) : f_(f) {}
    void put(const std::string& s) {
        if (err_ != 0) return;
        errno = 0;
        if (std::fwrite(s.data(), 1, s.size(), f_) != s.size()) err_ = errno ? errno : EIO;
    }
    [[nodiscard]] bool failed() const { return err_ != 0; }
    [[nodiscard]] std::string error() const {
        if (err_ == 0) return "";
        return std::string("cannot write ") + (f_ == stdout ? "standard output" : "the listing") +
               ": " + std::strerror(err_);
    }
    // Pushes out what is buffered; false when that failed.
    bool flush() {
        if (err_ == 0 && std::fflush(f_) != 0) err_ = errno ? errno : EIO;
        return err_ == 0;
    }
    [[nodiscard]] std::FILE* file() const { return f_; }

  private:
    std::FILE* f_;
    int err_ = 0;
};

} // namespace csmp::output
