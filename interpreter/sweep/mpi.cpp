#include "sweep/mpi.hpp"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <unistd.h>
#include <vector>

namespace csmp::sweep {

struct Mpi::Api {
    int (*init)(int*, int*);
    int (*send)(const char*, unsigned long long, int);
    int (*recv)(int, char**, unsigned long long*);
    void (*free)(char*);
    int (*max)(int);
    int (*finalize)();
    void (*abort)(int);
};

namespace {

bool under_launcher() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
        if (std::getenv(v)) return true;
    }
    return false;
}

std::vector<std::string> candidates() {
    std::vector<std::string> out;
    if (const char* m = std::getenv("CSMP_MPI_MODULE"); m && *m) out.emplace_back(m);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        out.push_back((exe.parent_path() / "libcsmp_mpi.so").string());
        out.push_back((exe.parent_path() / ".." / "lib" / "csmp" / "libcsmp_mpi.so").string());
    }
    return out;
}

template <class F> bool bind(void* h, const char* name, F& f) {
    f = reinterpret_cast<F>(dlsym(h, name));
    return f != nullptr;
}

} // namespace

std::unique_ptr<Mpi> Mpi::attach(std::string& why) {
    why.clear();
    if (!under_launcher()) return nullptr;
    void* h = nullptr;
    std::string tried;
    for (const auto& path : candidates()) {
        if (!std::filesystem::exists(path)) {
            tried += (tried.empty() ? "" : ", ") + path;
            continue;
        }
        // RTLD_GLOBAL: Open MPI's own plugins look their symbols up in libmpi.
        h = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
        if (!h) {
            why = "started under MPI, but its module '" + path + "' does not load: " + dlerror();
            return nullptr;
        }
        break;
    }
    if (!h) {
        why = "started under MPI, but csmp was built without its MPI module (libcsmp_mpi.so; "
              "looked for " +
              tried +
              "); install libopenmpi-dev and build again, or run shards instead "
              "(--shard K/N)";
        return nullptr;
    }
    std::unique_ptr<Mpi> m(new Mpi);
    m->handle_ = h;
    m->api_ = std::make_unique<Api>();
    Api& a = *m->api_;
    if (!bind(h, "csmp_mpi_init", a.init) || !bind(h, "csmp_mpi_send", a.send) ||
        !bind(h, "csmp_mpi_recv", a.recv) || !bind(h, "csmp_mpi_free", a.free) ||
        !bind(h, "csmp_mpi_max", a.max) || !bind(h, "csmp_mpi_finalize", a.finalize) ||
        !bind(h, "csmp_mpi_abort", a.abort)) {
        why = "the MPI module lacks a function (a module of another csmp version?)";
        m->api_.reset();
        return nullptr;
    }
    if (a.init(&m->rank_, &m->size_) != 0) {
        why = "MPI_Init failed";
        m->api_.reset();
        return nullptr;
    }
    return m;
}

Mpi::~Mpi() {
    if (api_) api_->finalize();
    // The module stays loaded: Open MPI's atexit handlers may still run code in it.
}

bool Mpi::send_to_root(const std::string& bytes) {
    return api_->send(bytes.data(), bytes.size(), 0) == 0;
}

bool Mpi::receive(int from, std::string& bytes) {
    char* data = nullptr;
    unsigned long long n = 0;
    const bool ok = api_->recv(from, &data, &n) == 0;
    if (ok) bytes.assign(data, n);
    api_->free(data);
    return ok;
}

int Mpi::max(int value) {
    return api_->max(value);
}

void Mpi::abort(int code) {
    api_->abort(code);
    std::_Exit(code);
}

} // namespace csmp::sweep
