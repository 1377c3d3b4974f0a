#pragma once
// Ctrl-C in Python during a long C++ call (a run, a sweep): while the call works without the
// GIL, the engine's stop polls (common/interrupt.h) reach this check, which takes the GIL at
// most every kPollPeriod on the calling thread and runs Python's pending signal handlers
// (PyErr_CheckSignals). When a handler raises (KeyboardInterrupt), the run stops at its next
// safe point as "interrupted", and the caller re-raises the handler's exception afterwards.
// Only Python's main thread runs signal handlers: on other threads the check never fires.
#include <atomic>
#include <chrono>
#include <thread>

#include <pybind11/pybind11.h>

#include "common/interrupt.h"

namespace hicsim {

class PythonSignalCheck final : public hic::InterruptCheck {
 public:
  static constexpr std::chrono::milliseconds kPollPeriod{5};

  // With the GIL held; installs itself on the calling thread until destroyed (GIL held).
  PythonSignalCheck();
  ~PythonSignalCheck() override;
  PythonSignalCheck(const PythonSignalCheck&) = delete;
  PythonSignalCheck& operator=(const PythonSignalCheck&) = delete;

  bool stop_requested() override;
  // The exception the signal handler raised, or None. GIL held.
  pybind11::object exception() const;

 private:
  std::thread::id owner_;
  std::chrono::steady_clock::time_point last_poll_;
  std::atomic<bool> stopped_{false};
  PyObject* exception_ = nullptr;  // a new reference once stopped
  hic::ScopedInterruptCheck installed_;
};

}  // namespace hicsim
