// Work done without the GIL on a worker thread (worker.hpp).
#include "worker.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace py = pybind11;

namespace csmp::python {

namespace {

// The workers running now. Never destroyed: a worker may still be finishing when the process's
// static objects go away.
struct Registry {
    std::mutex m;
    std::condition_variable cv;
    std::set<std::atomic<bool>*> running; // their cancel flags
    bool closed = false;                  // the interpreter is exiting: no new worker
};

Registry& registry() {
    static auto* r = new Registry;
    return *r;
}

unsigned long main_thread = 0; // PyThread_get_thread_ident() of threading.main_thread()

// The worker's end, as the waiting thread sees it.
struct Job {
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::exception_ptr failure;
};

// Joins the worker when the waiting function is left before it did: an exception, or the
// unwinding with which Python ends a daemon thread at exit. The worker uses the waiting
// function's frame, so it must have stopped before that frame goes.
struct Joiner {
    std::thread& t;
    std::atomic<bool>& cancel;
    ~Joiner() {
        if (t.joinable()) {
            cancel.store(true);
            t.join();
        }
    }
};

void exit_hook() {
    auto& reg = registry();
    // Without the GIL meanwhile: other threads may go on (the workers themselves need none).
    py::gil_scoped_release free;
    std::unique_lock<std::mutex> hold(reg.m);
    reg.closed = true;
    for (auto* c : reg.running)
        c->store(true);
    // Each stops at the end of its step (a run), after its case (a sweep), or when its
    // bounded translation ends.
    reg.cv.wait(hold, [&] { return reg.running.empty(); });
}

} // namespace

void without_gil(std::atomic<bool>& cancel, const std::atomic<bool>* token,
                 const std::function<void()>& work) {
    auto& reg = registry();
    {
        std::lock_guard<std::mutex> hold(reg.m);
        if (reg.closed) throw std::runtime_error("csmp: the Python interpreter is exiting");
        reg.running.insert(&cancel);
    }
    if (token && token->load()) cancel.store(true);
    const bool on_main = PyThread_get_thread_ident() == main_thread;
    Job job;
    std::thread t;
    try {
        t = std::thread([&] {
            try {
                work();
            } catch (...) {
                job.failure = std::current_exception();
            }
            {
                std::lock_guard<std::mutex> hold(job.m);
                job.done = true;
            }
            job.cv.notify_all();
            {
                std::lock_guard<std::mutex> hold(reg.m);
                reg.running.erase(&cancel);
            }
            reg.cv.notify_all();
        });
    } catch (...) { // no thread (std::system_error): the exit hook must not wait for it
        std::lock_guard<std::mutex> hold(reg.m);
        reg.running.erase(&cancel);
        throw;
    }
    Joiner joiner{t, cancel};
    bool interrupted = false;
    // The GIL is given up and taken back by plain calls, not by a destructor: taking it back
    // may unwind this thread at exit, and an unwind must not start in a noexcept function.
    PyThreadState* state = PyEval_SaveThread();
    for (;;) {
        {
            std::unique_lock<std::mutex> hold(job.m);
            // 50 ms: Ctrl-C and a token are seen within that (plus the step under way).
            if (job.cv.wait_for(hold, std::chrono::milliseconds(50), [&] { return job.done; }))
                break;
        }
        if (token && token->load()) cancel.store(true);
        if (on_main && !interrupted) {
            PyEval_RestoreThread(state);
            if (PyErr_CheckSignals() != 0) { // KeyboardInterrupt: kept set, raised below
                interrupted = true;
                cancel.store(true);
            }
            state = PyEval_SaveThread();
        }
    }
    t.join();
    PyEval_RestoreThread(state);
    if (interrupted) throw py::error_already_set();
    if (job.failure) std::rethrow_exception(job.failure);
}

void briefly_without_gil(const std::function<void()>& work) {
    auto& reg = registry();
    std::atomic<bool> unused{false}; // the hook sets it; nothing here can stop on it
    {
        std::lock_guard<std::mutex> hold(reg.m);
        if (reg.closed) throw std::runtime_error("csmp: the Python interpreter is exiting");
        reg.running.insert(&unused);
    }
    std::exception_ptr failure;
    PyThreadState* state = PyEval_SaveThread(); // (plain calls: see without_gil)
    try {
        work();
    } catch (...) {
        failure = std::current_exception();
    }
    {
        std::lock_guard<std::mutex> hold(reg.m);
        reg.running.erase(&unused);
    }
    reg.cv.notify_all();
    PyEval_RestoreThread(state);
    if (failure) std::rethrow_exception(failure);
}

void install_exit_hook(py::module_& m) {
    auto threading = py::module_::import("threading");
    main_thread = threading.attr("main_thread")().attr("ident").cast<unsigned long>();
    m.def("_exit_hook", &exit_hook,
          "cancels every running csmp worker and waits for them (run by atexit)");
    py::module_::import("atexit").attr("register")(m.attr("_exit_hook"));
}

} // namespace csmp::python
