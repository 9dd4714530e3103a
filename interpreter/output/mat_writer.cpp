#include "output/mat_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <limits>
#include <set>
#include <unistd.h>

namespace csmp::output {

namespace {

// MAT v5 data types and array classes (MAT-File Format, level 5, tables 1-3 and 1-4).
enum : std::uint32_t {
    miINT8 = 1,
    miUINT8 = 2,
    miINT32 = 5,
    miUINT32 = 6,
    miDOUBLE = 9,
    miMATRIX = 14,
    mxSTRUCT_CLASS = 2,
    mxCHAR_CLASS = 4,
    mxDOUBLE_CLASS = 6,
};

// Every data element is padded to a multiple of 8 bytes.
constexpr std::uint64_t padded(std::uint64_t n) {
    return (n + 7) / 8 * 8;
}

// Bytes of a tag (8) plus its padded data.
constexpr std::uint64_t element(std::uint64_t data) {
    return 8 + padded(data);
}

// A little buffer of the header parts of an element, written in the machine's byte order (the
// file's 'IM' endian indicator is written the same way, so a reader swaps when it must).
struct Bytes {
    std::vector<char> b;
    void u32(std::uint32_t v) { raw(&v, 4); }
    void i32(std::int32_t v) { raw(&v, 4); }
    void raw(const void* p, std::size_t n) {
        const auto* c = static_cast<const char*>(p);
        b.insert(b.end(), c, c + n);
    }
    void pad() { b.resize(padded(b.size()), '\0'); }
    void tag(std::uint32_t type, std::uint64_t n) {
        u32(type);
        u32(static_cast<std::uint32_t>(n));
    }
    // Array flags, dimensions and an empty name: the start of a matrix's sub-elements.
    void matrix_head(std::uint32_t cls, std::int32_t rows, std::int32_t cols,
                     const std::string& name) {
        tag(miUINT32, 8);
        u32(cls);
        u32(0);
        tag(miINT32, 8);
        i32(rows);
        i32(cols);
        tag(miINT8, name.size());
        raw(name.data(), name.size());
        pad();
    }
};

// Bytes of a matrix's sub-elements before its data: flags, dims, name.
std::uint64_t matrix_head_size(const std::string& name) {
    return element(8) + element(8) + element(name.size());
}

} // namespace

std::string MatWriter::field_name(const std::string& n) {
    std::string out;
    for (char c : n) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_')
            out += c;
        else if (c == '(' || c == '-' || c == ',')
            out += '_';
    }
    if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "V" + out;
    return out.substr(0, 63);
}

MatWriter::MatWriter(std::string path) : file_(std::move(path)) {}

MatWriter::~MatWriter() {
    if (rows_) std::fclose(rows_);
}

void MatWriter::fail(const std::string& why) {
    if (error_.empty()) error_ = "cannot write '" + file_.target() + "': " + why;
}

bool MatWriter::open() {
    if (!file_.open()) {
        error_ = file_.error();
        return false;
    }
    if (file_.temporary().empty()) { // a device or a pipe: written in place, without seeks
        fail("a MAT file is written with seeks and needs a regular file");
        return false;
    }
    // The 128-byte header: 116 bytes of text, 8 of subsystem offset, version 0x0100, 'IM'.
    std::string text = "MATLAB 5.0 MAT-file, written by csmp";
    text.resize(116, ' ');
    Bytes h;
    h.raw(text.data(), text.size());
    h.raw("\0\0\0\0\0\0\0\0", 8);
    const std::uint16_t version = 0x0100, endian = ('M' << 8) | 'I';
    h.raw(&version, 2);
    h.raw(&endian, 2);
    file_.write(h.b.data(), h.b.size());
    if (file_.failed()) error_ = file_.error();
    return !failed();
}

void MatWriter::begin_run(const RunHeader& h) {
    if (failed()) return;
    run_ = h.run;
    title_ = h.title;
    names_ = {"TIME"};
    names_.insert(names_.end(), h.names.begin(), h.names.end());
    names_.insert(names_.end(), h.recorded.begin(), h.recorded.end());
    count_ = 0;
    // The scratch file: made beside the target (not in a memory-backed /tmp) and unlinked at
    // once, so nothing is left behind whatever happens to the process.
    const std::string scratch = file_.temporary() + ".rows";
    const int fd = ::open(scratch.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        fail(std::strerror(errno));
        return;
    }
    ::unlink(scratch.c_str());
    if (rows_) std::fclose(rows_);
    rows_ = ::fdopen(fd, "w+");
    if (!rows_) {
        ::close(fd);
        fail(std::strerror(errno));
    }
}

// Every row, print and output times alike: each variable is known at each of them.
void MatWriter::row(double time, const std::vector<double>& values, RowKind) {
    if (failed() || !rows_) return;
    const std::size_t n = names_.size() - 1;
    if (std::fwrite(&time, sizeof time, 1, rows_) != 1 ||
        std::fwrite(values.data(), sizeof(double), std::min(n, values.size()), rows_) !=
            std::min(n, values.size())) {
        fail(std::strerror(errno));
        return;
    }
    for (std::size_t k = values.size(); k < n; ++k) { // (a short row: NaN for the missing)
        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::fwrite(&nan, sizeof nan, 1, rows_);
    }
    ++count_;
}

void MatWriter::end_run(const RunEnd&) {
    if (!failed() && rows_) write_run();
    if (rows_) std::fclose(rows_);
    rows_ = nullptr;
}

// The run as a 1x1 struct `runN`: the header parts are written in order; each column's data is
// placed at its offset by one pass over the scratch rows (pwrite), so only a block of rows is
// ever in memory.
void MatWriter::write_run() {
    const std::size_t cols = names_.size();
    const std::uint64_t rows = static_cast<std::uint64_t>(count_);
    std::vector<std::string> fields;
    std::set<std::string> seen;
    for (const auto& n : names_) {
        std::string f = field_name(n);
        while (!seen.insert(f).second)
            f = f.size() < 63 ? f + "_" : f.substr(0, 60) + std::to_string(seen.size());
        fields.push_back(f);
    }
    fields.emplace_back("title");
    std::size_t longest = 0;
    for (const auto& f : fields)
        longest = std::max(longest, f.size());
    const std::uint32_t name_len =
        static_cast<std::uint32_t>(std::max<std::size_t>(32, padded(longest + 1)));

    const std::string name = struct_name_.empty() ? "run" + std::to_string(run_) : struct_name_;
    struct_name_.clear();
    const std::uint64_t column_bytes = element(matrix_head_size("") + element(rows * 8));
    const std::uint64_t title_bytes = element(matrix_head_size("") + element(title_.size()));
    const std::uint64_t body = matrix_head_size(name) + 8 /* field name length */ +
                               element(std::uint64_t{name_len} * fields.size()) +
                               cols * column_bytes + title_bytes;
    if (body > 0xFFFFFFFFull) {
        fail("run " + std::to_string(run_) +
             " has too many rows for a MAT v5 file (4 GB a run); "
             "write it with --csv");
        return;
    }
    Bytes head;
    head.tag(miMATRIX, body);
    head.matrix_head(mxSTRUCT_CLASS, 1, 1, name);
    head.u32((4u << 16) | miINT32); // the field name length, as a small data element
    head.u32(name_len);
    head.tag(miINT8, std::uint64_t{name_len} * fields.size());
    for (const auto& f : fields) {
        std::string padded_name = f;
        padded_name.resize(name_len, '\0');
        head.raw(padded_name.data(), padded_name.size());
    }
    head.pad();
    file_.write(head.b.data(), head.b.size());
    std::FILE* out = file_.stream();
    if (file_.failed() || std::fflush(out) != 0) {
        fail(file_.failed() ? file_.error() : std::strerror(errno));
        return;
    }
    const long start = std::ftell(out);

    // Each column: its matrix head, then rows*8 bytes of data, laid out one after another.
    std::vector<std::uint64_t> data_at(cols);
    for (std::size_t c = 0; c < cols; ++c) {
        Bytes m;
        m.tag(miMATRIX, column_bytes - 8);
        m.matrix_head(mxDOUBLE_CLASS, static_cast<std::int32_t>(rows), 1, "");
        m.tag(miDOUBLE, rows * 8);
        const std::uint64_t at = static_cast<std::uint64_t>(start) + c * column_bytes;
        data_at[c] = at + m.b.size();
        if (::pwrite(::fileno(out), m.b.data(), m.b.size(), static_cast<off_t>(at)) !=
            static_cast<ssize_t>(m.b.size())) {
            fail(std::strerror(errno));
            return;
        }
    }
    // One pass over the scratch rows, a block at a time.
    constexpr std::size_t kBlockRows = 4096;
    std::vector<double> block(kBlockRows * cols), column(kBlockRows);
    std::rewind(rows_);
    for (std::uint64_t done = 0; done < rows;) {
        const std::size_t n =
            static_cast<std::size_t>(std::min<std::uint64_t>(kBlockRows, rows - done));
        if (std::fread(block.data(), sizeof(double) * cols, n, rows_) != n) {
            fail("the scratch rows could not be read back");
            return;
        }
        for (std::size_t c = 0; c < cols; ++c) {
            for (std::size_t r = 0; r < n; ++r)
                column[r] = block[r * cols + c];
            const auto bytes = static_cast<ssize_t>(n * sizeof(double));
            if (::pwrite(::fileno(out), column.data(), static_cast<std::size_t>(bytes),
                         static_cast<off_t>(data_at[c] + done * 8)) != bytes) {
                fail(std::strerror(errno));
                return;
            }
        }
        done += n;
    }
    // The title, then the stream continues after everything.
    Bytes t;
    t.tag(miMATRIX, title_bytes - 8);
    t.matrix_head(mxCHAR_CLASS, 1, static_cast<std::int32_t>(title_.size()), "");
    t.tag(miUINT8, title_.size());
    t.raw(title_.data(), title_.size());
    t.pad();
    if (std::fseek(out, start + static_cast<long>(cols * column_bytes), SEEK_SET) != 0) {
        fail(std::strerror(errno));
        return;
    }
    file_.write(t.b.data(), t.b.size());
    if (file_.failed()) error_ = file_.error();
}

bool MatWriter::close() {
    if (rows_) end_run({});
    if (failed()) return false;
    if (!file_.commit()) error_ = file_.error();
    return !failed();
}

} // namespace csmp::output
