// Work done without the GIL, safely: on a worker thread of its own while the calling thread
// waits, so that Ctrl-C, a CancelToken and the interpreter's exit can all stop it.
//
// Why not simply release the GIL around the work: (1) only the main thread sees signals, and it
// must wake to see them; (2) at interpreter exit Python ends a daemon thread that wants the GIL
// back by unwinding its stack (pthread_exit), and an unwind out of pybind11's noexcept
// gil_scoped_release destructor, or past a joinable std::thread, is std::terminate. Here the GIL
// is taken back by plain calls in a function that may be unwound, whose guard cancels and joins
// the worker first; and an atexit hook (install_exit_hook) cancels every running worker and
// waits for them before Python finalises, and refuses new ones after.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <functional>

namespace csmp::python {

// Runs `work` on a worker thread while this one waits without the GIL. `cancel` is what the
// work watches (RunOptions::cancel, RunnerOptions::cancel, TranslateOptions::compile_cancel):
// it is set when Ctrl-C reaches the main thread, when `token` (may be null) is set, and when
// the interpreter exits. A KeyboardInterrupt is raised once the work has stopped; an exception
// of the work is rethrown. Throws RuntimeError when the interpreter is exiting.
void without_gil(std::atomic<bool>& cancel, const std::atomic<bool>* token,
                 const std::function<void()>& work);

// Runs short work that nothing can cancel (an evaluation, reading a deck's files) on this
// thread without the GIL, at the cost of no thread: Ctrl-C is seen when it returns. The exit
// hook waits for it too. Throws RuntimeError when the interpreter is exiting.
void briefly_without_gil(const std::function<void()>& work);

// Registers (with Python's atexit) the hook that cancels and waits for every running worker,
// and notes which thread is the main one (the one signals reach). Call once, at import.
void install_exit_hook(pybind11::module_& m);

} // namespace csmp::python
