#include "sweep/files.hpp"

#include <sys/stat.h>

namespace csmp::sweep {

namespace {

// The MAT structs' fields after TIME (which MatWriter puts first): the long table's columns
// but TIME; the summary's numeric columns with STATUS where END_TIME stands (END_TIME is
// the struct's TIME).
std::vector<std::string> long_fields(const Layout& l) {
    auto f = l.long_columns();
    f.erase(f.begin() + static_cast<std::ptrdiff_t>(time_column(l)));
    return f;
}

std::vector<std::string> summary_fields(const Layout& l) {
    auto f = l.summary_numeric_columns();
    f[time_column(l)] = "STATUS";
    return f;
}

// Starts a struct of column vectors (TIME first, then `fields`) in the MAT file.
void begin_struct(output::MatWriter& mat, const char* name, const char* title,
                  std::vector<std::string> fields) {
    output::RunHeader h;
    h.title = title;
    h.names = std::move(fields);
    mat.name_next_struct(name);
    mat.begin_run(h);
}

bool regular_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

} // namespace

void Files::Csv::write(const std::string& text) {
    file->write(text);
    bytes += text.size();
    hash.add(text);
}

bool Files::open(std::string& why) {
    auto make = [&](const std::string& path, const std::vector<std::string>& header, Csv& f) {
        if (path.empty()) return true;
        f.file = std::make_unique<io::AtomicFile>(path);
        if (!f.file->open()) {
            why = f.file->error();
            return false;
        }
        f.write(csv_line(header));
        return true;
    };
    if (!make(names_.csv, layout_.long_columns(), csv_) ||
        !make(names_.summary, layout_.summary_columns(), summary_))
        return false;
    if (!names_.mat.empty()) {
        mat_ = std::make_unique<output::MatWriter>(names_.mat);
        if (!mat_->open()) {
            why = mat_->error();
            return false;
        }
        begin_struct(*mat_, "sweep", "csmp sweep: the long table", long_fields(layout_));
    }
    return true;
}

CaseOutcome::Rendered Files::render(const CaseOutcome& c,
                                    const std::vector<SummaryRow>& rows) const {
    CaseOutcome::Rendered out;
    if (!names_.csv.empty()) out.csv = long_csv(c);
    if (!names_.summary.empty()) {
        for (const auto& r : rows)
            out.summary += summary_csv(layout_, r);
    }
    out.done = true;
    return out;
}

void Files::take(const CaseOutcome& c) {
    const auto rows = c.rendered.done && !mat_ ? std::vector<SummaryRow>{} : summarise(layout_, c);
    const CaseOutcome::Rendered fresh = c.rendered.done ? CaseOutcome::Rendered{} : render(c, rows);
    const CaseOutcome::Rendered& text = c.rendered.done ? c.rendered : fresh;
    if (csv_) csv_.write(text.csv);
    if (summary_) summary_.write(text.summary);
    if (!mat_) return;
    scratch_.clear();
    const std::size_t n = long_rows(layout_, c, scratch_);
    const std::size_t width = layout_.long_columns().size();
    const std::size_t time_at = time_column(layout_);
    std::vector<double> row;
    for (std::size_t k = 0; k < n; ++k) {
        const double* r = scratch_.data() + k * width;
        row.assign(r, r + time_at);
        row.insert(row.end(), r + time_at + 1, r + width);
        mat_->row(r[time_at], row, {});
    }
    for (const auto& s : rows) {
        std::vector<double> v = s.numeric(); // CASE, swept, RUN, END_TIME, finals, ranges
        const std::size_t end_at = time_column(layout_);
        const double end_time = v[end_at];
        v[end_at] = s.status == CaseStatus::Ok ? 0 : s.status == CaseStatus::Failed ? 1 : 2;
        v.insert(v.begin(), end_time); // TIME first, as MatWriter's rows have it
        mat_summary_.push_back(std::move(v));
    }
}

bool Files::close(std::string& why) {
    bool ok = true;
    auto first = [&](const std::string& e) {
        if (ok) why = e;
        ok = false;
    };
    for (auto* f : {&csv_, &summary_}) {
        if (!*f) continue;
        const std::string& path = f == &csv_ ? names_.csv : names_.summary;
        if (!f->file->commit()) {
            first(f->file->error());
        } else if (names_.shard && regular_file(path)) {
            // The record after the file: a file without one is a shard not (known) finished.
            // (None for /dev/null or /dev/stdout, which merge cannot read back anyway.)
            ShardRecord r = *names_.shard;
            r.bytes = f->bytes;
            r.hash = f->hash.h;
            io::AtomicFile record(record_path(path));
            if (record.open()) record.write(format_record(r));
            if (!record.commit()) first(record.error());
        }
    }
    if (mat_) {
        mat_->end_run({});
        begin_struct(*mat_, "summary", "csmp sweep: the summary", summary_fields(layout_));
        for (const auto& v : mat_summary_)
            mat_->row(v[0], std::vector<double>(v.begin() + 1, v.end()), {});
        mat_->end_run({});
        if (!mat_->close()) first(mat_->error());
    }
    return ok;
}

} // namespace csmp::sweep
