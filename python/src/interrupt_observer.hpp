#pragma once
// Lets Ctrl-C stop a run started from Python. The GIL is released while an optimizer runs, so
// Python cannot act on a signal by itself; this observer takes the GIL back at most every 50 ms
// of a run to let Python check for signals (PyErr_CheckSignals, which does something only in the
// main thread). A pending KeyboardInterrupt stops the run; the caller then raises it
// (pybind11::error_already_set). It only reads the clock otherwise: the run's numbers are the same.

#include "starling/core/observer.hpp"

#include <pybind11/pybind11.h>

#include <chrono>

namespace starling::python {

class InterruptObserver final : public Observer {
  public:
    Verdict on_iteration(const Progress&) override {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_check_ < std::chrono::milliseconds(50)) return Verdict::proceed;
        last_check_ = now;
        pybind11::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {
            interrupted_ = true;
            return Verdict::stop;
        }
        return Verdict::proceed;
    }
    // True when a signal handler raised: the Python error is set in this thread.
    bool interrupted() const { return interrupted_; }

  private:
    std::chrono::steady_clock::time_point last_check_ = std::chrono::steady_clock::now();
    bool interrupted_ = false;
};

}  // namespace starling::python
