#pragma once
// A process-wide stop request (SIGINT, SIGTERM), set from a signal handler and polled by
// long-running loops at safe points (the sample loop between samples, the sweep between
// variants), which then end as "interrupted" with everything written so far kept.
#include <atomic>

namespace hic {

inline std::atomic<int>& interrupt_signal() {
  static std::atomic<int> signal{0};
  return signal;
}
// Async-signal-safe: a lock-free atomic store.
inline void request_interrupt(int signal_number) { interrupt_signal().store(signal_number); }
inline bool interrupt_requested() { return interrupt_signal().load(std::memory_order_relaxed) != 0; }

}  // namespace hic
