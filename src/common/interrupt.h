#pragma once
// A process-wide stop request (SIGINT, SIGTERM), set from a signal handler and polled by
// long-running loops at safe points (the sample loop between samples, the sweep between
// variants), which then end as "interrupted" with everything written so far kept.
//
// Beside it, a thread may install an InterruptCheck, a second source of stop requests seen
// only by the threads it is installed on: the Python module's polls Python's pending signals,
// so that Ctrl-C (or a notebook's interrupt) stops the run of the thread that started it and
// not the runs of other threads. A sweep installs its caller's check in its worker threads.
#include <atomic>

namespace hic {

inline std::atomic<int>& interrupt_signal() {
  static std::atomic<int> signal{0};
  return signal;
}
// Async-signal-safe: a lock-free atomic store.
inline void request_interrupt(int signal_number) { interrupt_signal().store(signal_number); }

class InterruptCheck {
 public:
  virtual ~InterruptCheck() = default;
  // True once a stop is requested; called often (every few samples), so it must be cheap.
  virtual bool stop_requested() = 0;
};

// The calling thread's check (null when none).
inline InterruptCheck*& thread_interrupt_check() {
  thread_local InterruptCheck* check = nullptr;
  return check;
}

// Installs `check` on the calling thread for the scope's lifetime (null installs none).
class ScopedInterruptCheck {
 public:
  explicit ScopedInterruptCheck(InterruptCheck* check) : previous_(thread_interrupt_check()) {
    thread_interrupt_check() = check;
  }
  ~ScopedInterruptCheck() { thread_interrupt_check() = previous_; }
  ScopedInterruptCheck(const ScopedInterruptCheck&) = delete;
  ScopedInterruptCheck& operator=(const ScopedInterruptCheck&) = delete;

 private:
  InterruptCheck* previous_;
};

inline bool interrupt_requested() {
  if (interrupt_signal().load(std::memory_order_relaxed) != 0) return true;
  InterruptCheck* const check = thread_interrupt_check();
  return check != nullptr && check->stop_requested();
}

}  // namespace hic
