// The listing (print tables, printer plots) as a checked stream: the first failed write is
// remembered with its reason, so a closed pipe (`csmp run DECK | head`) or a full disk under
// stdout ends the run with exit 74 instead of being lost silently.
//
// A listing goes to a stdio stream (the CLI's stdout) or into a string (the library API: the
// browser and Python hosts get the same text the CLI prints).
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace csmp::output {

class ListingStream {
  public:
    explicit ListingStream(std::FILE* f) : f_(f) {}
    explicit ListingStream(std::string* text) : text_(text) {}
    ListingStream() = default; // discards what it is given (a host that wants no listing)
    void put(const std::string& s) {
        if (err_ != 0 || (!f_ && !text_)) return;
        if (text_) {
            text_->append(s);
            return;
        }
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
        if (err_ == 0 && f_ && std::fflush(f_) != 0) err_ = errno ? errno : EIO;
        return err_ == 0;
    }
    // A fresh stream to the same place (a table printed inside a printer plot).
    [[nodiscard]] ListingStream same_target() const {
        if (text_) return ListingStream(text_);
        return f_ ? ListingStream(f_) : ListingStream();
    }

  private:
    std::FILE* f_ = nullptr;
    std::string* text_ = nullptr;
    int err_ = 0;
};

} // namespace csmp::output
