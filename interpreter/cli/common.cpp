#include "cli/common.hpp"

#include "io/files.hpp"

#include <cstdio>

namespace csmp::cli {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

namespace {
extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    g_stop.store(true, std::memory_order_relaxed);
}
} // namespace

void install_signal_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // A closed pipe is an error to report (EPIPE, exit 74), not a silent death.
    std::signal(SIGPIPE, SIG_IGN);
}

std::optional<Model> translate(const std::string& path, const Loading& how, int& code) {
    std::string why;
    const auto text = io::read_text_file(path, why);
    if (!text) {
        std::fprintf(stderr, "csmp: error: cannot read deck '%s': %s\n", path.c_str(), why.c_str());
        code = kIoError;
        return std::nullopt;
    }
    TranslateOptions options;
    options.read_disk = true;
    options.fortran = how.fortran;
    options.exact_samples = how.exact_samples;
    options.set = how.set;
    options.limits = how.limits;
    options.compile = how.compile;
    options.compile_cancel = &g_stop; // the compiler is killed on SIGINT/SIGTERM
    auto model = Model::translate(*text, path, options);
    if (how.compile && g_stop.load()) {
        std::fprintf(stderr, "csmp: interrupted while compiling the deck\n");
        code = kInterrupted + g_signal;
        return std::nullopt;
    }
    return model;
}

std::optional<Model> load(const std::string& path, const Loading& how, int& code) {
    auto model = translate(path, how, code);
    if (!model) return std::nullopt;
    // Notes (which FUNCTION is used, ...) are for `csmp check`; runs show warnings and errors.
    if (!how.quiet)
        std::fputs(model->messages_text(how.show_notes || !model->ok()).c_str(), stderr);
    if (!model->ok()) {
        if (!how.quiet)
            std::fprintf(stderr,
                         "csmp: %zu error%s; the deck was not run (PROBLEM CANNOT BE EXECUTED)\n",
                         model->error_count(), model->error_count() == 1 ? "" : "s");
        code = kModelError;
        return std::nullopt;
    }
    return model;
}

} // namespace csmp::cli
