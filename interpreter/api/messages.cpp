#include "api/messages.hpp"

namespace csmp::api {

Message to_message(const diag::Diagnostic& d, const diag::Sink& sink) {
    const auto where = sink.origin(d.loc.line);
    Message m;
    m.severity = d.severity == diag::Severity::Error     ? Severity::Error
                 : d.severity == diag::Severity::Warning ? Severity::Warning
                                                         : Severity::Note;
    m.file = where.file;
    m.line = d.loc.line > 0 ? where.line : 0;
    m.column = d.loc.col;
    m.message = d.message;
    m.card = d.card;
    m.formatted = diag::format(d, where);
    return m;
}

} // namespace csmp::api
