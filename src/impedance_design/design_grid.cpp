#include "impedance_design/design_grid.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "common/interrupt.h"
#include "impedance_design/environment_cases.h"

namespace hic::impedance_design {

DesignGrid run_grid(const CandidateEvaluator& evaluator, int threads,
                    std::vector<double> through) {
  const auto start = std::chrono::steady_clock::now();
  const DesignSpec& spec = evaluator.spec();
  DesignGrid grid;
  through.resize(spec.free.size(), 0.0);
  grid.through = through;
  grid.x = range_values(spec.free[0], false);
  grid.y = range_values(spec.free[1], false);
  const std::size_t nx = grid.x.size(), total = nx * grid.y.size();
  grid.cells.resize(total);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> stopped{false};
  // The caller's stop check on every worker; Python's fires on the calling thread only, which
  // works too, and its stop ends the others at their next candidate.
  InterruptCheck* const check = thread_interrupt_check();
  auto work = [&] {
    const ScopedInterruptCheck installed(check);
    try {
      for (std::size_t k; (k = next.fetch_add(1)) < total;) {
        if (stopped.load(std::memory_order_relaxed) || interrupt_requested()) {
          stopped = true;
          break;
        }
        std::vector<double> values = through;
        values[0] = grid.x[k % nx];
        values[1] = grid.y[k / nx];
        grid.cells[k] = evaluator.evaluate(values);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next = total;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  grid.interrupted = stopped;
  if (grid.interrupted) return grid;
  // The pick is sequential over the index: deterministic.
  for (std::size_t k = 0; k < total; ++k) {
    const CandidateResult& c = grid.cells[k];
    if (!c.feasible) continue;
    ++grid.feasible;
    if (!grid.best || evaluator.better(c, grid.cells[*grid.best])) grid.best = k;
  }
  grid.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return grid;
}

}  // namespace hic::impedance_design
